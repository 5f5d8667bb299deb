#pragma once
// The atmosphere LUT knobs the benchmarks sweep (orders, table resolutions,
// scattering precision, presets) and the timed precompute of one setting:
// shared by `skyglass-bench precompute` and `skyglass-bench trade`.
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/atmosphere/lut_settings.hpp"

#include <glm/glm.hpp>

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace skyglass::core {
class Context;
}
namespace skyglass::passes::atmosphere {
class SkyQueryNode;
}

namespace skyglass::bench {

/// The sweep: every preset x size x format x orders combination is one case.
struct LutMatrix {
  std::vector<std::string> orders{"1", "2", "4", "8", "adaptive"};
  std::vector<std::string> sizes{"half", "default", "double"};
  std::vector<std::string> formats{"fp16", "fp32"};
  std::vector<std::string> presets{"default"};
  std::vector<std::string> wavelengths{"3"};  ///< LutSettings::wavelengths values
  atmosphere::ScatteringSize base{32, 128, 32, 8};
  double epsilon = atmosphere::LutSettings{}.epsilon;

  /// Consumes `flag` (--orders, --sizes, --formats, --presets, --wavelengths, --base, --epsilon)
  /// reading its value with `value`; false for any other flag.
  bool parse_flag(const std::string& flag, const std::function<const std::string&()>& value);
  /// UsageError for an unknown value.
  void check() const;
  /// The usage lines of the flags above.
  static std::string usage();
};

/// A case of the matrix: "default" is the base size (with the default 2D
/// tables), "half" and "double" scale every table axis; "adaptive" orders use
/// the matrix's epsilon, "preset" keeps the preset's own count.
atmosphere::LutSettings lut_settings_for(const LutMatrix& m, const std::string& preset, const std::string& size,
                                         const std::string& format, const std::string& orders,
                                         const std::string& wavelengths = "3");

/// The precompute step columns: (pass-name prefix, column name).
const std::vector<std::pair<std::string, std::string>>& precompute_steps();

struct PrecomputeTiming {
  uint32_t orders_used = 0;
  std::map<std::string, double> step_ms;  ///< per column of precompute_steps()
  double total_ms = 0.0;                  ///< sum of the steps (queries and readback not included)
  std::vector<glm::vec4> results;         ///< sky query results, 5 vec4 per query
};

/// Runs the precompute of `s` on a fresh executor (every node runs), each pass
/// submitted on its own and timed by wall clock; with `query` also evaluates
/// `queries` (SkyView mode) on the new tables.
PrecomputeTiming time_precompute(core::Context& ctx, const atmosphere::AtmosphereParameters& params,
                                 const atmosphere::LutSettings& s, const passes::atmosphere::SkyQueryNode* query = nullptr,
                                 const std::vector<glm::vec4>& queries = {});

/// JITs every precompute pipeline (both formats, the adaptive measurement) on
/// tiny tables before anything is timed: llvmpipe compiles at first dispatch.
void warm_up_precompute(core::Context& ctx);

double mib(uint64_t bytes);

}  // namespace skyglass::bench
