#pragma once
// Runs the precomputation (and optional queries) on an executor and brings the
// results back to the host: what the CLI, the benchmark and the tests share.
// The readback is a graph node (a side effect copying the persistent tables into
// imported host-visible buffers), so the compiler orders and synchronizes it.
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "passes/atmosphere/lut_cache.hpp"
#include "passes/atmosphere/sky_query_node.hpp"
#include "rendergraph/executor/executor.hpp"

#include <array>
#include <optional>
#include <vector>

namespace skyglass::passes::atmosphere {

/// One table read back as floats (RGBA per texel, x fastest, then y, then z).
struct HostTable {
  uint32_t width = 0, height = 0, depth = 0;
  std::vector<float> rgba;
};

struct HostLuts {
  HostTable transmittance, scattering, single_mie, irradiance;
};

struct PrecomputeRun {
  rg::FrameStats stats;
  uint32_t orders = 0;               ///< orders in the tables (adaptive: the orders used)
  /// Adaptive runs: order k's largest relative contribution at index k - 2.
  std::vector<double> order_contributions;
  std::optional<HostLuts> tables;    ///< with read_tables
  std::vector<glm::vec4> results;    ///< query results (5 vec4 per query)
  std::vector<std::string> restored;  ///< cache stages uploaded from the disk cache (no pass of theirs ran)
  std::vector<std::string> stored;    ///< cache stages written to the disk cache
  bool orders_from_cache = false;     ///< adaptive: the order count came from the disk cache (no contributions)
};

struct RunRequest {
  bool read_tables = false;
  bool time_each_pass = false;
  std::vector<glm::vec4> queries;
  QueryMode mode = QueryMode::SkyView;
  std::optional<uint32_t> orders;  ///< override of settings().orders (or of the adaptive count)
  LutCache* cache = nullptr;       ///< tables kept on disk across processes (null = none)
};

/// Declares, compiles and executes one frame: the LUT nodes, then the queries and
/// the readback if requested. Cached nodes whose key is unchanged do not run.
/// With adaptive settings (and no `orders` override), the first call first runs one
/// frame per order until the last order's contribution is below epsilon, records
/// the count in `luts` (set_adaptive_orders) and in the result, then the frame.
/// With a cache, stages found on disk are uploaded instead of computed, and those
/// computed are written (PrecomputeRun::restored / stored say which).
PrecomputeRun run_frame(core::Context& ctx, rg::Executor& executor, AtmosphereLuts& luts,
                        const SkyQueryNode* query_node, const RunRequest& request);

/// Converts fp16 / fp32 table bytes to floats.
std::vector<float> table_floats(const void* data, size_t texels, VkFormat format);
/// Scattering and single-Mie tables as stored (sky-ray rows: log of the value, lookups.glsl) to radiance.
void decode_log_table(HostTable& t);

}  // namespace skyglass::passes::atmosphere
