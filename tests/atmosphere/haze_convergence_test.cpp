// Convergence of the integrations along table rays in haze: the village scenes'
// 30 km visibility puts ~13 optical depths of Mie along a horizontal ray near
// the ground, so the transmittance from the viewer falls by orders of magnitude
// within a few segments. The default segment counts (300 single, 50 multiple) and
// the fast preset's (50, 20) must give the sky luminance of a converged
// integration (400, 200) within a few percent. With the multiple-scattering
// trapezoid over uniform segments this was up to 30 % off at default counts
// (docs/atmosphere-luts.md). Small tables: the property is along rays, not
// between texels. 100 single segments (the default until it went to 300 for the
// default tables' texel centres) stays checked as the lower bound it was.
#include "tests/atmosphere/atmosphere_test_support.hpp"

namespace skyglass::test {
namespace {

class AtmosphereHazeConvergenceTest : public AtmosphereGpuTest {};

std::vector<glm::vec4> sky_queries() {
  std::vector<glm::vec4> q;  // 10 m up: altitude, view zenith, sun zenith, azimuth (deg)
  for (float view : {0.0f, 40.0f, 75.0f, 85.0f, 89.0f, 91.0f, 100.0f})
    for (float sun : {20.0f, 45.0f, 70.0f, 85.0f, 94.0f})
      for (float azimuth : {0.0f, 90.0f, 180.0f}) q.push_back({10.0f, view, sun, azimuth});
  return q;
}

std::vector<double> luminances(const pa::PrecomputeRun& r, size_t count) {
  std::vector<double> l;
  for (size_t i = 0; i < count; ++i) l.push_back(r.results[pa::SkyQueryNode::k_vec4_per_result * i].w);
  return l;
}

TEST_F(AtmosphereHazeConvergenceTest, SkyLuminanceMatchesAConvergedIntegrationIn30KmHaze) {
  const atmo::AtmosphereParameters haze = atmo::with_visibility_km(atmo::earth(), 30.0);
  pa::RunRequest request;
  request.queries = sky_queries();
  atmo::LutSettings converged = small_settings(3);
  converged.single_segments = 400;
  converged.multiple_segments = 200;
  const std::vector<double> ref = luminances(run(haze, converged, request), request.queries.size());

  struct Case {
    const char* name;
    uint32_t single, multiple;
    double max_error;  // measured at these sizes: 1.8e-2 (100/50) / 6.9e-2 (fast)
  };
  const atmo::LutSettings defaults, fast = atmo::LutSettings::fast();
  for (const Case& c : {Case{"default", defaults.single_segments, defaults.multiple_segments, 0.025},
                        Case{"former default", 100, 50, 0.025},
                        Case{"fast", fast.single_segments, fast.multiple_segments, 0.09}}) {
    atmo::LutSettings s = small_settings(3);
    s.single_segments = c.single;
    s.multiple_segments = c.multiple;
    const std::vector<double> l = luminances(run(haze, s, request), request.queries.size());
    std::vector<double> errors;
    for (size_t i = 0; i < l.size(); ++i) {
      ASSERT_TRUE(std::isfinite(l[i]) && l[i] > 0.0) << "query " << i;
      errors.push_back(std::abs(l[i] - ref[i]) / ref[i]);
    }
    const ErrorStats e = ErrorStats::of(errors);
    e.print(std::string("30 km haze, segments ") + c.name + " " + std::to_string(c.single) + "/" +
            std::to_string(c.multiple) + " vs 400/200");
    EXPECT_LT(e.max, c.max_error) << c.name;
  }
}

}  // namespace
}  // namespace skyglass::test
