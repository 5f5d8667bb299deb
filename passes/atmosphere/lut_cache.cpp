#include "passes/atmosphere/lut_cache.hpp"

#include "engine/atmosphere/cache_keys.hpp"
#include "engine/core/context.hpp"
#include "engine/core/formats.hpp"
#include "engine/core/image.hpp"
#include "engine/core/transfer.hpp"
#include "shaders/shader_registry.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>

namespace skyglass::passes::atmosphere {
namespace {

// Every table the precomputation writes is a storage image; the seeded copy gets
// the same usage (plus what the pool adds), so realize() never has to recreate it.
constexpr VkImageUsageFlags k_table_usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
// Restored tables wait in the layout their readers sample them in.
constexpr VkImageLayout k_restored_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

// Shaders whose SPIR-V makes the tables' bytes (the precomputation and the projection).
constexpr shaders::ShaderId k_precompute_shaders[] = {
    shaders::ShaderId::atmosphere_transmittance_comp,
    shaders::ShaderId::atmosphere_direct_irradiance_comp,
    shaders::ShaderId::atmosphere_single_scattering_fp16_comp,
    shaders::ShaderId::atmosphere_single_scattering_fp32_comp,
    shaders::ShaderId::atmosphere_scattering_density_comp,
    shaders::ShaderId::atmosphere_indirect_irradiance_comp,
    shaders::ShaderId::atmosphere_multiple_scattering_fp16_comp,
    shaders::ShaderId::atmosphere_multiple_scattering_fp32_comp,
    shaders::ShaderId::atmosphere_spectral_projection_accumulate_fp16_comp,
    shaders::ShaderId::atmosphere_spectral_projection_accumulate_fp32_comp,
    shaders::ShaderId::atmosphere_spectral_projection_finish_fp16_comp,
    shaders::ShaderId::atmosphere_spectral_projection_finish_fp32_comp,
    shaders::ShaderId::atmosphere_spectral_projection_irradiance_comp,
};

atmo::Hasher& add_string(atmo::Hasher& h, const std::string& s) {
  h.add(uint64_t(s.size()));
  for (unsigned char c : s) h.add(uint64_t(c));
  return h;
}

void add_settings(atmo::Hasher& h, const atmo::LutSettings& s) {
  for (uint32_t v : {s.transmittance_width, s.transmittance_height, s.irradiance_width,   s.irradiance_height,
                     s.scattering.r,        s.scattering.mu,        s.scattering.mu_s,    s.scattering.nu,
                     s.density.r,           s.density.mu,           s.density.mu_s,       s.density.nu,
                     s.density_directions,  s.single_segments,      s.multiple_segments,  s.orders,
                     s.max_orders,          s.wavelengths,          uint32_t(s.adaptive), uint32_t(s.fp32_scattering)})
    h.add(uint64_t(v));
  h.add(s.epsilon);
}

void add_desc(atmo::Hasher& h, const rg::ImageDesc& d) {
  for (uint32_t v : {d.width, d.height, d.depth, d.mip_levels, d.array_layers, uint32_t(d.format)}) h.add(uint64_t(v));
}

// Payload: u32 version, u32 table count, then per table u32 name length, the
// name, u32 width, height, depth, format, u64 byte count, the texels.
class Writer {
 public:
  void u32(uint32_t v) { raw(&v, 4); }
  void u64(uint64_t v) { raw(&v, 8); }
  void raw(const void* p, size_t n) {
    const auto* b = static_cast<const std::byte*>(p);
    bytes.insert(bytes.end(), b, b + n);
  }
  std::vector<std::byte> bytes;
};

class Reader {
 public:
  explicit Reader(std::span<const std::byte> b) : b_(b) {}
  bool u32(uint32_t& v) { return raw(&v, 4); }
  bool u64(uint64_t& v) { return raw(&v, 8); }
  bool raw(void* p, size_t n) {
    if (n > b_.size() - at_) return false;
    std::memcpy(p, b_.data() + at_, n);
    at_ += n;
    return true;
  }
  bool span(size_t n, std::span<const std::byte>& out) {
    if (n > b_.size() - at_) return false;
    out = b_.subspan(at_, n);
    at_ += n;
    return true;
  }
  bool done() const { return at_ == b_.size(); }

 private:
  std::span<const std::byte> b_;
  size_t at_ = 0;
};

struct StoredTable {
  std::string name;  ///< the expected table's id's name (parse checks it)
  rg::ImageDesc desc;
  std::span<const std::byte> texels;
};

// Empty string when the payload holds exactly `expected` (names and descriptions, in order).
std::string parse(std::span<const std::byte> payload,
                  const std::vector<std::pair<rg::PersistentId, rg::ImageDesc>>& expected,
                  std::vector<StoredTable>& out) {
  Reader r(payload);
  uint32_t version = 0, count = 0;
  if (!r.u32(version) || version != LutCache::k_payload_version)
    return "payload version " + std::to_string(version) + ", this build reads " +
           std::to_string(LutCache::k_payload_version);
  if (!r.u32(count) || count != expected.size())
    return "holds " + std::to_string(count) + " tables, expected " + std::to_string(expected.size());
  for (const auto& [id, desc] : expected) {
    const std::string& name = id.name();
    uint32_t length = 0, w = 0, h = 0, d = 0, format = 0;
    uint64_t bytes = 0;
    std::string stored;
    if (!r.u32(length) || length > 256) return "malformed table name";
    stored.resize(length);
    if (!r.raw(stored.data(), length)) return "truncated table name";
    if (stored != name) return "table '" + stored + "' where '" + name + "' was expected";
    if (!r.u32(w) || !r.u32(h) || !r.u32(d) || !r.u32(format) || !r.u64(bytes)) return "truncated table header";
    if (w != desc.width || h != desc.height || d != desc.depth || VkFormat(format) != desc.format)
      return "table '" + name + "' has another size or format than this graph's";
    const uint64_t want = uint64_t(w) * h * d * core::format_texel_size(desc.format);
    StoredTable t{name, desc, {}};
    if (bytes != want || !r.span(size_t(bytes), t.texels)) return "table '" + name + "' has the wrong byte count";
    out.push_back(t);
  }
  if (!r.done()) return "trailing bytes after the tables";
  return {};
}

// The graph's cached passes and persistent resources by their cross-frame ids.
struct GraphIndex {
  std::map<rg::PersistentId, uint32_t> passes, resources;
  explicit GraphIndex(const rg::RenderGraph& graph) {
    for (uint32_t i = 0; i < graph.passes().size(); ++i)
      if (graph.passes()[i].cache_id) passes.emplace(*graph.passes()[i].cache_id, i);
    for (uint32_t i = 0; i < graph.resources().size(); ++i)
      if (graph.resources()[i].persistent_id) resources.emplace(*graph.resources()[i].persistent_id, i);
  }
  bool has_all(const CacheStage& s) const {
    for (const rg::PersistentId& p : s.passes)
      if (!passes.count(p)) return false;
    for (const auto* ids : {&s.tables, &s.scratch})
      for (const rg::PersistentId& n : *ids)
        if (!resources.count(n)) return false;
    return true;
  }
};

bool resident(const CacheStage& s, const rg::RenderGraph& graph, const GraphIndex& index,
              const rg::ResourcePool& pool) {
  for (const rg::PersistentId& p : s.passes)
    if (pool.cache_key(p) != graph.passes()[index.passes.at(p)].cache_key) return false;
  return true;
}

std::string hex(uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016" PRIx64, v);
  return b;
}

// The file of a stage: its name and a hash of the context key, its passes' cache
// keys and its tables' descriptions; empty when the graph lacks part of it.
std::string stage_file_name(uint64_t context_key, const CacheStage& stage, const rg::RenderGraph& graph,
                            const GraphIndex& index) {
  if (!index.has_all(stage)) return {};
  atmo::Hasher h;
  h.add(context_key);
  add_string(h, stage.name);
  for (const rg::PersistentId& p : stage.passes)
    add_string(h, p.name()).add(graph.passes()[index.passes.at(p)].cache_key);
  for (const auto* ids : {&stage.tables, &stage.scratch})
    for (const rg::PersistentId& n : *ids)
      add_desc(add_string(h, n.name()), graph.resources()[index.resources.at(n)].image);
  return stage.name + "-" + hex(h.value());
}

}  // namespace

LutCacheOptions lut_cache_options(const std::optional<std::string>& flag) {
  LutCacheOptions o;
  const char* env = std::getenv("SKYGLASS_LUT_CACHE");
  std::string dir;
  if (flag)
    dir = *flag;
  else if (env && env[0])
    dir = env;
  else if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && xdg[0])
    dir = std::string(xdg) + "/skyglass/luts";
  else if (const char* home = std::getenv("HOME"); home && home[0])
    dir = std::string(home) + "/.cache/skyglass/luts";
  if (dir == "off") dir.clear();
  o.directory = dir;
  if (const char* max = std::getenv("SKYGLASS_LUT_CACHE_MAX_MIB"); max && max[0]) {
    char* end = nullptr;
    const double mib = std::strtod(max, &end);
    if (end == max || *end != '\0' || !(mib >= 0.0) || mib > 1e9)
      throw std::invalid_argument(std::string("SKYGLASS_LUT_CACHE_MAX_MIB='") + max +
                                  "': give the LUT cache's size limit in MiB, a number >= 0 (0 = no limit)");
    o.max_bytes = uint64_t(mib * 1024.0 * 1024.0);
  }
  return o;
}

LutCache::LutCache(core::Context& ctx, const LutCacheOptions& options)
    : ctx_(ctx), files_(options.directory, options.max_bytes, [](const std::string& m) {
        std::fprintf(stderr, "[skyglass] warning: LUT cache: %s\n", m.c_str());
      }) {
  // Results can differ between devices and driver builds (float rounding, fp16
  // conversion): the pipeline cache UUID changes with every driver build.
  const core::DeviceInfo& info = ctx.info();
  const VkPhysicalDeviceProperties& p = ctx.properties();
  atmo::Hasher h;
  h.add(uint64_t(k_payload_version));
  add_string(h, info.name);
  add_string(h, info.driver_name);
  add_string(h, info.driver_info);
  h.add(uint64_t(p.vendorID)).add(uint64_t(p.deviceID)).add(uint64_t(p.driverVersion));
  for (uint8_t b : p.pipelineCacheUUID) h.add(uint64_t(b));
  for (shaders::ShaderId shader : k_precompute_shaders) {
    const std::span<const uint32_t> words = shaders::spirv(shader);
    h.add(uint64_t(words.size()));
    for (uint32_t w : words) h.add(uint64_t(w));
  }
  context_key_ = h.value();
}

std::string LutCache::entry_name(const CacheStage& stage, const rg::RenderGraph& graph) const {
  return stage_file_name(context_key_, stage, graph, GraphIndex(graph));
}

std::vector<std::string> LutCache::restore(const AtmosphereLuts& luts, const rg::RenderGraph& graph,
                                           rg::ResourcePool& pool, uint32_t orders) {
  const std::vector<CacheStage> stages = luts.cache_stages(orders);
  const GraphIndex index(graph);
  std::map<uint32_t, size_t> stage_of;  // pass index -> stage
  for (size_t i = 0; i < stages.size(); ++i)
    for (const rg::PersistentId& p : stages[i].passes)
      if (index.passes.count(p)) stage_of[index.passes.at(p)] = i;
  std::vector<bool> in_place(stages.size(), false);
  std::vector<std::string> restored;
  for (size_t i = 0; i < stages.size(); ++i) {
    const CacheStage& stage = stages[i];
    if (!index.has_all(stage)) continue;
    if (resident(stage, graph, index, pool)) {
      in_place[i] = true;
      continue;
    }
    // A stage whose inputs will be computed this frame runs again anyway (the
    // compiler reruns every cached pass downstream of one that runs).
    bool upstream = true;
    for (const rg::PersistentId& p : stage.passes)
      for (const rg::AccessRecord& a : graph.passes()[index.passes.at(p)].accesses) {
        if (a.write || a.version == 0) continue;
        const auto producer = stage_of.find(graph.resources()[a.resource].producers[a.version - 1]);
        if (producer != stage_of.end() && producer->second != i && !in_place[producer->second]) upstream = false;
      }
    if (!upstream) continue;
    const std::string name = stage_file_name(context_key_, stage, graph, index);
    if (bad_.count(name)) continue;  // reported once; the stage recomputes and replaces it
    std::optional<std::vector<std::byte>> payload = files_.get(name);
    if (!payload) continue;
    std::vector<std::pair<rg::PersistentId, rg::ImageDesc>> expected;
    for (const rg::PersistentId& t : stage.tables)
      expected.emplace_back(t, graph.resources()[index.resources.at(t)].image);
    std::vector<StoredTable> tables;
    const std::string problem = parse(*payload, expected, tables);
    if (!problem.empty()) {
      bad_.insert(name);
      const std::string path = files_.path_of(name).string();
      std::fprintf(stderr, "[skyglass] warning: LUT cache: cache file %s ignored: %s; recomputing it\n", path.c_str(),
                   problem.c_str());
      continue;
    }
    for (size_t t = 0; t < tables.size(); ++t)  // parse() returned them in the order of stage.tables
      pool.seed_image(stage.tables[t], tables[t].desc, k_table_usage, tables[t].texels, k_restored_layout);
    for (const rg::PersistentId& s : stage.scratch)
      pool.seed_scratch_image(s, graph.resources()[index.resources.at(s)].image, k_table_usage);
    for (const rg::PersistentId& p : stage.passes) pool.seed_cache_key(p, graph.passes()[index.passes.at(p)].cache_key);
    in_place[i] = true;
    on_disk_.insert(name);
    restored.push_back(stage.name);
  }
  return restored;
}

std::vector<std::string> LutCache::store(const AtmosphereLuts& luts, const rg::RenderGraph& graph,
                                         rg::ResourcePool& pool, uint32_t orders) {
  std::vector<std::string> stored;
  if (!files_.writable()) return stored;
  const GraphIndex index(graph);
  for (const CacheStage& stage : luts.cache_stages(orders)) {
    if (!index.has_all(stage) || !resident(stage, graph, index, pool)) continue;
    const std::string name = stage_file_name(context_key_, stage, graph, index);
    if (!on_disk_.insert(name).second) continue;
    // Another process may have written it since this one looked, or this one
    // never looked (its upstream stage was missing): a file that passes its
    // checks is not written again, one that fails them is replaced.
    const std::filesystem::path path = files_.path_of(name);
    std::error_code ec;
    if (std::filesystem::exists(path, ec) && !files_.rejected().count(path.string()) && !bad_.count(name) &&
        files_.get(name))
      continue;
    Writer w;
    w.u32(k_payload_version);
    w.u32(uint32_t(stage.tables.size()));
    bool complete = true;
    for (const rg::PersistentId& id : stage.tables) {
      const std::string& t = id.name();
      rg::ResourceState state;
      const core::Image* image = pool.persistent_image(id, &state);
      if (!image || state.layout == VK_IMAGE_LAYOUT_UNDEFINED) {
        complete = false;
        break;
      }
      const std::vector<std::byte> texels = core::read_image(ctx_, *image, state.layout);
      const VkExtent3D e = image->extent();
      w.u32(uint32_t(t.size()));
      w.raw(t.data(), t.size());
      for (uint32_t v : {e.width, e.height, e.depth, uint32_t(image->format())}) w.u32(v);
      w.u64(texels.size());
      w.raw(texels.data(), texels.size());
    }
    if (complete && files_.put(name, w.bytes)) stored.push_back(stage.name);
  }
  return stored;
}

std::optional<uint32_t> LutCache::adaptive_orders(const AtmosphereLuts& luts) {
  atmo::Hasher h;
  h.add(context_key_).add(luts.keys().multiple_base);
  add_settings(h, luts.settings());
  const std::optional<std::vector<std::byte>> payload = files_.get("atmosphere.adaptive-" + hex(h.value()));
  uint32_t version = 0, orders = 0;
  Reader r(payload ? std::span<const std::byte>(*payload) : std::span<const std::byte>{});
  if (!payload || !r.u32(version) || version != k_payload_version || !r.u32(orders) || !r.done() || orders < 2 ||
      orders > luts.settings().max_orders)
    return std::nullopt;
  return orders;
}

void LutCache::store_adaptive_orders(const AtmosphereLuts& luts, uint32_t orders) {
  atmo::Hasher h;
  h.add(context_key_).add(luts.keys().multiple_base);
  add_settings(h, luts.settings());
  Writer w;
  w.u32(k_payload_version);
  w.u32(orders);
  files_.put("atmosphere.adaptive-" + hex(h.value()), w.bytes);
}

}  // namespace skyglass::passes::atmosphere
