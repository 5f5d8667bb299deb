// Caching of the precomputation nodes through the compiled graph: several frames
// on ONE executor (its pool remembers the last cache key of each pass), small
// tables. Which passes ran is read from the executor's FrameStats (executed and
// skipped-cached pass names); the sky query is a side effect that reads the
// tables every frame, so no LUT node is ever culled.
#include "tests/atmosphere/atmosphere_test_support.hpp"

#include <set>

namespace skyglass::test {
namespace {

class AtmosphereCacheTest : public VulkanTest {};

using Names = std::set<std::string>;

atmo::LutSettings tiny_settings() { return small_lut_settings(3); }

bool is_precompute(const std::string& name) {
  return name.rfind("atmosphere.", 0) == 0 && name != "atmosphere.query" && name != "atmosphere.readback";
}

const Names k_order1_nodes{"atmosphere.transmittance", "atmosphere.direct_irradiance", "atmosphere.single_scattering"};
const Names k_multiple_nodes{"atmosphere.scattering_density.2",  "atmosphere.indirect_irradiance.2",
                             "atmosphere.multiple_scattering.2", "atmosphere.scattering_density.3",
                             "atmosphere.indirect_irradiance.3", "atmosphere.multiple_scattering.3"};

Names all_nodes() {
  Names n = k_order1_nodes;
  n.insert(k_multiple_nodes.begin(), k_multiple_nodes.end());
  return n;
}

struct Frame {
  Names executed, skipped;
  std::vector<glm::vec4> results;
};

class Frames {
 public:
  explicit Frames(core::Context& ctx) : ctx_(ctx), luts_(ctx), query_(ctx), executor_(ctx) {}

  Frame run(const atmo::AtmosphereParameters& p, const atmo::LutSettings& s) {
    luts_.configure(p, s);
    pa::RunRequest request;
    // A ground-looking and a sky-looking viewer at 1 km, sun 60 deg: both see the ground albedo.
    request.queries = {{1000.0f, 120.0f, 60.0f, 30.0f}, {1000.0f, 70.0f, 60.0f, 30.0f}};
    const pa::PrecomputeRun r = pa::run_frame(ctx_, executor_, luts_, &query_, request);
    Frame f;
    for (const auto& pass : r.stats.passes)
      if (is_precompute(pass.name)) f.executed.insert(pass.name);
    for (const auto& name : r.stats.skipped)
      if (is_precompute(name)) f.skipped.insert(name);
    for (const auto& name : r.stats.culled) ADD_FAILURE() << "culled pass " << name;
    f.results = r.results;
    return f;
  }

 private:
  core::Context& ctx_;
  pa::AtmosphereLuts luts_;
  pa::SkyQueryNode query_;
  rg::Executor executor_;
};

std::string join(const Names& n) {
  std::string s;
  for (const auto& x : n) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "(none)" : s;
}

bool same_results(const Frame& a, const Frame& b) {
  if (a.results.size() != b.results.size()) return false;
  for (size_t i = 0; i < a.results.size(); ++i)
    if (a.results[i] != b.results[i]) return false;
  return true;
}

TEST_F(AtmosphereCacheTest, SecondFrameRunsNoPrecomputePass) {
  Frames frames(ctx());
  const atmo::AtmosphereParameters p = atmo::earth();
  const Frame first = frames.run(p, tiny_settings());
  EXPECT_EQ(first.executed, all_nodes()) << join(first.executed);
  EXPECT_TRUE(first.skipped.empty()) << join(first.skipped);
  const Frame second = frames.run(p, tiny_settings());
  std::printf("frame 2 (same parameters): executed %s; skipped %zu\n", join(second.executed).c_str(),
              second.skipped.size());
  EXPECT_TRUE(second.executed.empty()) << join(second.executed);
  EXPECT_EQ(second.skipped, all_nodes()) << join(second.skipped);
  EXPECT_TRUE(same_results(first, second)) << "cached tables must give the same query results";
}

TEST_F(AtmosphereCacheTest, GroundAlbedoRerunsOnlyOrdersTwoAndUp) {
  Frames frames(ctx());
  atmo::AtmosphereParameters p = atmo::earth();
  const Frame first = frames.run(p, tiny_settings());
  ASSERT_EQ(first.executed, all_nodes());
  p.ground_albedo = {0.3, 0.3, 0.3};
  const Frame changed = frames.run(p, tiny_settings());
  std::printf("albedo 0.1 -> 0.3: executed %s\n", join(changed.executed).c_str());
  EXPECT_EQ(changed.executed, k_multiple_nodes) << join(changed.executed);
  EXPECT_EQ(changed.skipped, k_order1_nodes) << join(changed.skipped);
  EXPECT_FALSE(same_results(first, changed)) << "the albedo must change what the viewer sees";
  const Frame again = frames.run(p, tiny_settings());
  EXPECT_TRUE(again.executed.empty()) << join(again.executed);
  EXPECT_TRUE(same_results(changed, again));
}

TEST_F(AtmosphereCacheTest, SolarIrradianceDoesNotRerunTransmittance) {
  Frames frames(ctx());
  atmo::AtmosphereParameters p = atmo::earth();
  ASSERT_EQ(frames.run(p, tiny_settings()).executed, all_nodes());
  p.solar_irradiance = {1.0, 1.0, 1.0};
  const Frame changed = frames.run(p, tiny_settings());
  std::printf("solar irradiance changed: executed %s; skipped %s\n", join(changed.executed).c_str(),
              join(changed.skipped).c_str());
  Names expected = all_nodes();
  expected.erase("atmosphere.transmittance");
  EXPECT_EQ(changed.executed, expected) << join(changed.executed);
  EXPECT_EQ(changed.skipped, Names{"atmosphere.transmittance"}) << join(changed.skipped);
}

}  // namespace
}  // namespace skyglass::test
