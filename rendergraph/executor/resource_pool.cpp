#include "rendergraph/executor/resource_pool.hpp"

#include "rendergraph/executor/imports.hpp"

#include "engine/core/context.hpp"
#include "engine/core/formats.hpp"
#include "engine/core/transfer.hpp"
#include "rendergraph/executor/executor.hpp"

#include <algorithm>
#include <sstream>
#include <string>
#include <stdexcept>

namespace skyglass::rg {
namespace {

core::ImageCreateInfo image_info(const ResourceNode& node, VkImageUsageFlags usage) {
  core::ImageCreateInfo info;
  info.width = node.image.width;
  info.height = node.image.height;
  info.depth = node.image.depth;
  info.mip_levels = node.image.mip_levels;
  info.array_layers = node.image.array_layers;
  info.format = node.image.format;
  info.usage = usage;
  info.name = node.name;
  return info;
}

// `wrote` counts only writes that surely happened: a conditional pass whose
// draws and dispatches were discarded (or may have been) wrote nothing for sure.
bool executed_touches(const RenderGraph& graph, const CompiledGraph& compiled, uint32_t resource, bool* wrote,
                      const std::map<uint32_t, ConditionOutcome>& conditional) {
  bool touched = false;
  for (const CompiledPass& cp : compiled.order) {
    const auto outcome = conditional.find(cp.pass);
    const bool ran = outcome == conditional.end() || outcome->second == ConditionOutcome::Ran;
    for (const AccessRecord& a : graph.passes()[cp.pass].accesses)
      if (a.resource == resource && a.kind == graph.resources()[resource].kind) {
        touched = true;
        if (a.write && ran) *wrote = true;
      }
  }
  return touched;
}

// Writes that also read what was there (their version - 1).
bool reads_previous(Access a) { return a == Access::StorageImageReadWrite || a == Access::ColorAttachmentBlend; }

}  // namespace

ResourcePool::~ResourcePool() { release_transients(); }

void ResourcePool::release_transients() {
  transient_image_storage_.clear();
  transient_buffer_storage_.clear();
  for (const core::Allocation& a : transient_memory_) ctx_.memory().free(a);
  transient_memory_.clear();
  transient_bytes_ = 0;
  transient_signature_.clear();
}

void ResourcePool::realize_transients(const RenderGraph& graph, const CompiledGraph& compiled) {
  // The frame's shape rarely changes, so physical transients are rebuilt only
  // when the set of (name, description, usage, alias group) changes.
  std::ostringstream sig;
  for (const CompiledResource& r : compiled.resources) {
    const ResourceNode& n = graph.resources()[r.resource];
    if (!r.used || n.lifetime != Lifetime::Transient) continue;
    sig << n.name << ':' << n.image.width << 'x' << n.image.height << 'x' << n.image.depth << '/' << n.image.mip_levels
        << '/' << n.image.array_layers << '/' << n.image.format << '/' << n.buffer.size << '/' << r.image_usage << '/'
        << r.buffer_usage << '/' << r.alias_group << ';';
  }
  const std::string signature = sig.str();
  // The size check matters for graphs without transients (signature always empty).
  if (signature == transient_signature_ && transient_images_.size() == compiled.resources.size()) return;
  release_transients();
  transient_images_.assign(compiled.resources.size(), nullptr);
  transient_buffers_.assign(compiled.resources.size(), nullptr);

  std::vector<bool> done(compiled.resources.size(), false);
  // Images of one alias group are bound to one memory range sized for the largest.
  for (const AliasGroup& group : compiled.alias_groups) {
    std::vector<uint32_t> images;
    for (uint32_t r : group.resources)
      if (graph.resources()[r].kind == ResourceKind::Image) images.push_back(r);
    if (images.size() < 2) continue;
    VkMemoryRequirements merged{0, 1, ~0u};
    for (uint32_t r : images) {
      VkMemoryRequirements req =
          core::Image::requirements(ctx_, image_info(graph.resources()[r], compiled.resources[r].image_usage));
      merged.size = std::max(merged.size, req.size);
      merged.alignment = std::max(merged.alignment, req.alignment);
      merged.memoryTypeBits &= req.memoryTypeBits;
    }
    if (merged.memoryTypeBits == 0) continue;  // no common memory type: give each its own
    core::Allocation memory =
        ctx_.memory().allocate(merged, core::MemoryUsage::DeviceLocal, false, "alias group of " + graph.resources()[images[0]].name);
    transient_memory_.push_back(memory);
    transient_bytes_ += memory.size;
    for (uint32_t r : images) {
      auto image = std::make_unique<core::Image>(core::Image::create_aliased(
          ctx_, image_info(graph.resources()[r], compiled.resources[r].image_usage), memory.memory, memory.offset));
      transient_images_[r] = image.get();
      transient_image_storage_.push_back(std::move(image));
      done[r] = true;
    }
  }
  for (const CompiledResource& r : compiled.resources) {
    const ResourceNode& n = graph.resources()[r.resource];
    if (!r.used || n.lifetime != Lifetime::Transient || done[r.resource]) continue;
    if (n.kind == ResourceKind::Image) {
      auto image = std::make_unique<core::Image>(ctx_, image_info(n, r.image_usage));
      transient_bytes_ += core::Image::requirements(ctx_, image_info(n, r.image_usage)).size;
      transient_images_[r.resource] = image.get();
      transient_image_storage_.push_back(std::move(image));
    } else {
      auto buffer = std::make_unique<core::Buffer>(ctx_, n.buffer.size, r.buffer_usage, core::MemoryUsage::DeviceLocal, n.name);
      transient_bytes_ += n.buffer.size;
      transient_buffers_[r.resource] = buffer.get();
      transient_buffer_storage_.push_back(std::move(buffer));
    }
  }
  transient_signature_ = signature;
}

void ResourcePool::realize(const RenderGraph& graph, const CompiledGraph& compiled) {
  check_undefined_reads(graph, compiled);
  realize_transients(graph, compiled);
  images_ = transient_images_;
  buffers_ = transient_buffers_;

  for (const CompiledResource& r : compiled.resources) {
    const ResourceNode& n = graph.resources()[r.resource];
    if (n.lifetime == Lifetime::Imported) {
      if (!n.physical)
        throw std::logic_error("imported " + std::string(to_string(n.kind)) + " '" + n.name +
                               "' has no physical resource: import it with rg::import_" +
                               (n.kind == ResourceKind::Image ? "image" : "buffer") +
                               "(graph, object, ...) (rendergraph/executor/imports.hpp)");
      if (n.kind == ResourceKind::Image) images_[r.resource] = imported_image(n);
      else buffers_[r.resource] = imported_buffer(n);
    } else if (n.lifetime == Lifetime::Persistent && r.used) {
      Persistent& p = persistent_[*n.persistent_id];
      const bool fits = p.kind == n.kind &&
                        (n.kind == ResourceKind::Image
                             ? (p.image && p.image_desc == n.image && (p.image_usage & r.image_usage) == r.image_usage)
                             : (p.buffer && p.buffer_desc == n.buffer &&
                                (p.buffer_usage & r.buffer_usage) == r.buffer_usage));
      if (!fits) {
        // New or changed: (re)create with a usage superset so later frames that
        // use it differently (e.g. a copy for a debug dump) do not recreate it.
        p = Persistent{};
        p.kind = n.kind;
        if (n.kind == ResourceKind::Image) {
          p.image_desc = n.image;
          p.image_usage = r.image_usage | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                          VK_IMAGE_USAGE_TRANSFER_DST_BIT;
          p.image = std::make_unique<core::Image>(ctx_, image_info(n, p.image_usage));
          p.bytes = core::Image::requirements(ctx_, image_info(n, p.image_usage)).size;
        } else {
          p.buffer_desc = n.buffer;
          p.buffer_usage = r.buffer_usage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
          p.buffer = std::make_unique<core::Buffer>(ctx_, n.buffer.size, p.buffer_usage, core::MemoryUsage::DeviceLocal, n.name);
          p.bytes = n.buffer.size;
        }
        for (uint32_t skipped : compiled.skipped_cached)
          for (const AccessRecord& a : graph.passes()[skipped].accesses)
            if (a.write && a.resource == r.resource)
              throw std::logic_error("persistent resource '" + n.name + "' was recreated but its writer '" +
                                     graph.passes()[skipped].name +
                                     "' was skipped as cached: compile with ResourcePool::compile_context(graph)");
      }
      if (n.kind == ResourceKind::Image)
        images_[r.resource] = p.image.get();
      else
        buffers_[r.resource] = p.buffer.get();
    }
  }
}

CompileContext ResourcePool::compile_context(const RenderGraph& graph) const {
  CompileContext c;
  for (const ResourceNode& n : graph.resources()) {
    if (n.lifetime != Lifetime::Persistent) continue;
    auto it = persistent_.find(*n.persistent_id);
    if (it == persistent_.end()) continue;
    const Persistent& p = it->second;
    // A changed description means new memory next frame: its contents are gone.
    const bool same = p.kind == n.kind && (n.kind == ResourceKind::Image ? p.image_desc == n.image : p.buffer_desc == n.buffer);
    c.persistent.insert_or_assign(*n.persistent_id, CompileContext::PersistentInfo{p.state, same && p.contents_valid});
  }
  c.last_cache_keys = cache_keys_;
  return c;
}

void ResourcePool::commit_frame(const RenderGraph& graph, const CompiledGraph& compiled,
                                const std::map<uint32_t, ConditionOutcome>& conditional) {
  for (const CompiledResource& r : compiled.resources) {
    const ResourceNode& n = graph.resources()[r.resource];
    if (n.lifetime != Lifetime::Persistent || !r.used) continue;
    bool wrote = false;
    if (!executed_touches(graph, compiled, r.resource, &wrote, conditional)) continue;
    Persistent& p = persistent_[*n.persistent_id];
    p.state = r.final_state;
    if (wrote) {
      p.contents_valid = true;
      p.contents_undefined = false;
    }
  }
  for (const CompiledPass& cp : compiled.order) {
    const PassNode& pass = graph.passes()[cp.pass];
    if (!pass.cached()) continue;
    const auto outcome = conditional.find(cp.pass);
    if (outcome == conditional.end() || outcome->second == ConditionOutcome::Ran)
      cache_keys_.insert_or_assign(*pass.cache_id, pass.cache_key);
    else if (outcome->second == ConditionOutcome::Unknown)
      cache_keys_.erase(*pass.cache_id);  // its outputs may hold either key's contents
    // Discarded: the outputs still hold what the previous key made.
  }
}

ResourcePool::Persistent& ResourcePool::create_persistent_image(const PersistentId& id, const ImageDesc& desc,
                                                                VkImageUsageFlags usage) {
  Persistent& p = persistent_[id];
  p = Persistent{};
  p.kind = ResourceKind::Image;
  p.image_desc = desc;
  p.image_usage = usage | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  ResourceNode node;
  node.name = id.name();
  node.image = desc;
  p.image = std::make_unique<core::Image>(ctx_, image_info(node, p.image_usage));
  p.bytes = core::Image::requirements(ctx_, image_info(node, p.image_usage)).size;
  return p;
}

void ResourcePool::seed_image(const PersistentId& id, const ImageDesc& desc, VkImageUsageFlags usage,
                              std::span<const std::byte> texels, VkImageLayout layout) {
  const uint64_t expected =
      uint64_t(desc.width) * desc.height * desc.depth * desc.array_layers * core::format_texel_size(desc.format);
  if (desc.mip_levels != 1 || texels.size() != expected)
    throw std::invalid_argument("seed_image('" + id.name() + "'): " + std::to_string(texels.size()) +
                                " bytes for an image of " + std::to_string(expected) + " (one mip level)");
  Persistent& p = create_persistent_image(id, desc, usage);
  core::upload_image(ctx_, *p.image, texels, layout, false);
  // upload_image's last barrier makes the copy visible to every later command.
  p.state = ResourceState{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, layout};
  p.contents_valid = true;
}

void ResourcePool::seed_scratch_image(const PersistentId& id, const ImageDesc& desc, VkImageUsageFlags usage) {
  Persistent& p = create_persistent_image(id, desc, usage);
  p.state = ResourceState{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
  p.contents_valid = true;
  p.contents_undefined = true;
}

void ResourcePool::check_undefined_reads(const RenderGraph& graph, const CompiledGraph& compiled) const {
  for (const CompiledPass& cp : compiled.order)
    for (const AccessRecord& a : graph.passes()[cp.pass].accesses) {
      const ResourceNode& r = graph.resources()[a.resource];
      if (r.lifetime != Lifetime::Persistent || r.kind != ResourceKind::Image) continue;
      // Version 0 is what the resource held before the frame; a read-modify-write
      // producing version 1 reads it too.
      const bool reads_before_frame =
          (!a.write && a.version == 0) || (a.write && a.version == 1 && reads_previous(a.access));
      if (!reads_before_frame) continue;
      const auto it = persistent_.find(*r.persistent_id);
      if (it != persistent_.end() && it->second.contents_undefined)
        throw std::logic_error("pass '" + graph.passes()[cp.pass].name + "' reads persistent image '" + r.name +
                               "', seeded as scratch with undefined contents: the passes that write it must run "
                               "again (seed its contents instead, or seed none of its writers' keys)");
    }
}

void ResourcePool::invalidate_persistent() {
  for (auto& [name, p] : persistent_) p.contents_valid = false;
  cache_keys_.clear();
}

const core::Image* ResourcePool::persistent_image(const PersistentId& id, ResourceState* state) const {
  const auto it = persistent_.find(id);
  if (it == persistent_.end() || !it->second.image) return nullptr;
  if (state != nullptr) *state = it->second.state;
  return it->second.image.get();
}

std::optional<uint64_t> ResourcePool::cache_key(const PersistentId& pass) const {
  const auto it = cache_keys_.find(pass);
  if (it == cache_keys_.end()) return std::nullopt;
  return it->second;
}

const core::Image& ResourcePool::image(uint32_t resource) const {
  if (resource >= images_.size() || images_[resource] == nullptr)
    throw std::logic_error("render graph image #" + std::to_string(resource) + " has no physical image");
  return *images_[resource];
}

const core::Buffer& ResourcePool::buffer(uint32_t resource) const {
  if (resource >= buffers_.size() || buffers_[resource] == nullptr)
    throw std::logic_error("render graph buffer #" + std::to_string(resource) + " has no physical buffer");
  return *buffers_[resource];
}

uint64_t ResourcePool::persistent_bytes() const {
  uint64_t total = 0;
  for (const auto& [name, p] : persistent_) total += p.bytes;
  return total;
}

}  // namespace skyglass::rg
