#pragma once
// Shared helpers of the atmosphere tests: one precomputation frame on lavapipe
// (validation on, through VulkanTest), error statistics, and small LUT settings
// for tests whose property does not need the default sizes.
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/atmosphere/lut_settings.hpp"
#include "passes/atmosphere/lut_readback.hpp"
#include "tests/support/small_lut_settings.hpp"  // small_lut_settings(orders)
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
