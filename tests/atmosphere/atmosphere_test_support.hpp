#pragma once
// Shared helpers of the atmosphere tests: one precomputation frame on lavapipe
// (validation on, through VulkanTest), error statistics, and small LUT settings
// for tests whose property does not need the default sizes.
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/atmosphere/lut_settings.hpp"
#include "passes/atmosphere/lut_readback.hpp"
#include "tests/support/vulkan_test.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace skyglass::test {

namespace atmo = skyglass::atmosphere;
namespace pa = skyglass::passes::atmosphere;

/// Reduced sizes: 16 r x 64 mu x 16 mu_s x 8 nu, 8 x 16 density directions.
inline atmo::LutSettings small_settings(uint32_t orders) {
  atmo::LutSettings s;
  s.scattering = {16, 64, 16, 8};
  s.density_directions = 8;
  s.orders = orders;
  return s;
}

struct ErrorStats {
  double max = 0, p99 = 0, mean = 0;
  size_t count = 0;
  static ErrorStats of(std::vector<double> e) {
    ErrorStats s;
    s.count = e.size();
    if (e.empty()) return s;
    std::sort(e.begin(), e.end());
    s.max = e.back();
    s.p99 = e[std::min(e.size() - 1, size_t(std::ceil(0.99 * double(e.size()))) - 1)];
    for (double v : e) s.mean += v;
    s.mean /= double(e.size());
    return s;
  }
  void print(const std::string& what) const {
    std::printf("[ errors ] %-58s n=%-6zu max %.3e  p99 %.3e  mean %.3e\n", what.c_str(), count, max, p99, mean);
  }
};

/// Small tables (8 x 32 x 8 x 4 scattering, 64 x 16 transmittance, 16 x 8
/// irradiance, 8 x 16 density directions) for tests about behaviour, not accuracy.
inline atmo::LutSettings small_lut_settings(uint32_t orders) {
  atmo::LutSettings s;
  s.transmittance_width = 64;
  s.transmittance_height = 16;
  s.irradiance_width = 16;
  s.irradiance_height = 8;
  s.scattering = {8, 32, 8, 4};
  s.density_directions = 8;
  s.orders = orders;
  return s;
}

class AtmosphereGpuTest : public VulkanTest {
 protected:
  pa::PrecomputeRun run(const atmo::AtmosphereParameters& p, const atmo::LutSettings& s, pa::RunRequest request) {
    pa::AtmosphereLuts luts(ctx());
    luts.configure(p, s);
    pa::SkyQueryNode query(ctx());
    rg::Executor executor(ctx());
    return pa::run_frame(ctx(), executor, luts, &query, request);
  }
};

}  // namespace skyglass::test
