#pragma once
// The atmosphere tables kept on disk across processes. After a frame that ran a
// precomputation stage (AtmosphereLuts::cache_stages: the single-scattering steps,
// then orders >= 2, per band and projection with more wavelengths), its tables are
// read back and written as one cache file; a later process whose graph holds the
// same stage uploads them into the executor's persistent images and records the
// passes' keys, so the graph compiler skips those passes like in-process cached
// ones. A file's key covers the passes' own cache keys (engine/atmosphere/cache_keys.hpp),
// every LutSettings field, the tables' names, sizes and formats, the SPIR-V of
// the precomputation shaders, the payload version and the device and driver.
//
//   LutCache cache(ctx, {lut_cache_directory(flag), max_bytes});
//   luts.add(graph) ...; cache.restore(luts, graph, pool, luts.resolved_orders());
//   compile, execute ...; cache.store(luts, graph, pool, luts.resolved_orders());
//
// Layout, sharing rules and measured times: docs/lut-cache.md.
#include "engine/io/file_cache.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace skyglass::passes::atmosphere {

struct LutCacheOptions {
  std::filesystem::path directory;  ///< empty = no cache
  uint64_t max_bytes = 2ull << 30;  ///< least recently used files go beyond this (0 = no limit)
};

/// Where the cache lives: `flag` (a --lut-cache value) if given, else
/// SKYGLASS_LUT_CACHE if set and not empty, else $XDG_CACHE_HOME/skyglass/luts,
/// else $HOME/.cache/skyglass/luts; "off" (any of them) = empty path = no cache.
/// The size limit: SKYGLASS_LUT_CACHE_MAX_MIB (std::invalid_argument when it is
/// not a number >= 0; 0 = no limit), default 2 GiB.
LutCacheOptions lut_cache_options(const std::optional<std::string>& flag = std::nullopt);

class LutCache {
 public:
  /// Version of the payload inside the cache files (tables and their layout).
  static constexpr uint32_t k_payload_version = 1;

  /// `options.directory` must not be empty. Nothing touches the disk until the first restore().
  LutCache(core::Context& ctx, const LutCacheOptions& options);

  /// Before compiling `graph` (which holds luts.add(graph, orders)): every stage
  /// whose passes do not already hold their keys in `pool` and whose upstream
  /// stages are in place is looked up and, when found, seeded into `pool`.
  /// Returns the names of the stages restored. Never throws for a bad file.
  std::vector<std::string> restore(const AtmosphereLuts& luts, const rg::RenderGraph& graph, rg::ResourcePool& pool,
                                   uint32_t orders);
  /// After executing `graph`: writes every stage whose passes hold their keys in
  /// `pool` and that this cache has not restored or written before. Returns the
  /// names of the stages written. A directory that cannot be written warns once.
  std::vector<std::string> store(const AtmosphereLuts& luts, const rg::RenderGraph& graph, rg::ResourcePool& pool,
                                 uint32_t orders);

  /// Adaptive orders: the count an earlier process settled on for these tables.
  std::optional<uint32_t> adaptive_orders(const AtmosphereLuts& luts);
  void store_adaptive_orders(const AtmosphereLuts& luts, uint32_t orders);

  io::FileCache& files() { return files_; }
  /// The file name (without directory and extension) of `stage` in `graph`;
  /// empty when the graph lacks one of its passes.
  std::string entry_name(const CacheStage& stage, const rg::RenderGraph& graph) const;

 private:
  core::Context& ctx_;
  io::FileCache files_;
  uint64_t context_key_ = 0;       ///< device, driver, shaders, payload version
  std::set<std::string> on_disk_;  ///< entries restored or written by this process
  std::set<std::string> bad_;      ///< entries whose tables did not match their graph (reported, then replaced)
};

}  // namespace skyglass::passes::atmosphere
