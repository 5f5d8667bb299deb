// The engine's real frame graphs, composed and compiled on the CPU: a Renderer on
// a core::NoDevice context builds every node as a description, so these tests
// declare exactly the graph a frame renders (Renderer::first_frame_graph, the one
// `skyglass graph --dot` shows) for every mode: transparency technique x sky path
// x atmosphere on/off x lens warp, on a scene with BLEND draws and one without.
#include "engine/core/context.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "passes/transparency/technique_registry.hpp"
#include "rendergraph/compiled_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace skyglass::renderer {
namespace {

const std::filesystem::path k_assets = SKYGLASS_ASSET_DIR;

struct Lighting {
  const char* name;
  LightingMode mode;
  SkyPath sky;
};
constexpr Lighting k_lightings[] = {{"plain", LightingMode::Plain, SkyPath::Full},
                                    {"atmosphere-full", LightingMode::Atmosphere, SkyPath::Full},
                                    {"atmosphere-fast", LightingMode::Atmosphere, SkyPath::Fast}};
// Every registered technique (a new one is tested here once technique_passes names its passes).
std::vector<skyglass::Transparency> registered_techniques() {
  std::vector<skyglass::Transparency> all;
  for (const passes::TechniqueEntry& e : passes::techniques()) all.push_back(e.technique);
  return all;
}
const std::vector<skyglass::Transparency> k_techniques = registered_techniques();

// The passes each technique adds; the last one writes the composited radiance.
std::vector<std::string> technique_passes(skyglass::Transparency t) {
  switch (t) {
    case skyglass::Transparency::Forward:
      return {"transparency.forward"};
    case skyglass::Transparency::Wboit:
      return {"transparency.wboit.accumulate", "transparency.wboit.composite"};
    case skyglass::Transparency::LinkedList:
      return {"list.clear", "list.insert", "list.resolve"};
    case skyglass::Transparency::Reference:
      return {"reference.clear", "reference.insert", "reference.resolve"};
    case skyglass::Transparency::Inferred:
      return {"transparency.inferred.depth", "transparency.inferred.gbuffer", "transparency.inferred.lighting",
              "transparency.inferred.material"};
  }
  ADD_FAILURE() << "technique_passes() does not list the passes of technique " << int(t);
  return {};
}

struct Compiled {
  std::unique_ptr<rg::RenderGraph> graph = std::make_unique<rg::RenderGraph>();
  rg::CompiledGraph compiled;
  std::vector<std::string> order;  ///< executed passes
  bool runs(std::string_view pass) const { return std::find(order.begin(), order.end(), pass) != order.end(); }
  size_t position(std::string_view pass) const {
    const auto it = std::find(order.begin(), order.end(), pass);
    EXPECT_NE(it, order.end()) << "pass '" << pass << "' does not run";
    return size_t(it - order.begin());
  }
  bool any_runs_with_prefix(std::string_view prefix) const {
    return std::any_of(order.begin(), order.end(), [&](const std::string& n) { return n.starts_with(prefix); });
  }
};

class FrameGraphTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = std::make_unique<core::Context>(core::NoDevice{});
    transparent_ = std::make_unique<Renderer>(*context_);
    transparent_->load_scene(scene::load_gltf(k_assets / "gltf/AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb"));
    opaque_ = std::make_unique<Renderer>(*context_);
    opaque_->load_scene(scene::load_gltf(k_assets / "gltf/BoxTextured/glTF-Binary/BoxTextured.glb"));
  }
  static void TearDownTestSuite() {
    transparent_.reset();
    opaque_.reset();
    context_.reset();
  }

  static FrameSettings settings(const Lighting& l, skyglass::Transparency t, bool lens_warp) {
    FrameSettings s;
    s.width = 320;
    s.height = 180;
    s.lighting = l.mode;
    s.sky_path = l.sky;
    s.luts.orders = 2;
    s.transparency.technique = t;
    if (lens_warp)
      s.lens_warp = FrameSettings::LensWarp{
          480, 270, std::make_shared<const std::vector<glm::vec2>>(size_t(s.width) * s.height, glm::vec2(1.0f))};
    return s;
  }

  static Compiled compile(Renderer& r, const FrameSettings& s) {
    Compiled c;
    c.compiled = r.first_frame_graph(s, *c.graph);
    for (const rg::CompiledPass& p : c.compiled.order) c.order.push_back(c.graph->passes()[p.pass].name);
    return c;
  }

  static std::unique_ptr<core::Context> context_;
  static std::unique_ptr<Renderer> transparent_, opaque_;
};
std::unique_ptr<core::Context> FrameGraphTest::context_;
std::unique_ptr<Renderer> FrameGraphTest::transparent_, FrameGraphTest::opaque_;

TEST_F(FrameGraphTest, EveryModeComposesCompilesAndRunsItsStagesInOrder) {
  int modes = 0;
  for (const Lighting& l : k_lightings)
    for (skyglass::Transparency t : k_techniques)
      for (bool warp : {false, true}) {
        SCOPED_TRACE(std::string(l.name) + " " + std::string(passes::technique_name(t)) + (warp ? " lens-warp" : ""));
        const Compiled c = compile(*transparent_, settings(l, t, warp));
        ++modes;
        // The stages, in data order.
        const size_t gbuffer = c.position("gbuffer"), lighting = c.position("lighting");
        const size_t exposure = c.position("exposure"), tonemap = c.position("tonemap");
        const size_t readback = c.position("readback");
        EXPECT_LT(gbuffer, lighting);
        EXPECT_LT(exposure, tonemap);
        EXPECT_LT(tonemap, readback);
        EXPECT_TRUE(c.compiled.culled.empty()) << "culled " << c.graph->passes()[c.compiled.culled.front()].name;
        // Transparency composites into the lit radiance (its last pass after the
        // lighting; clears and depth copies may run earlier), before the lens warp
        // and the exposure.
        size_t last_transparent = 0;
        for (const std::string& p : technique_passes(t)) last_transparent = std::max(last_transparent, c.position(p));
        EXPECT_EQ(last_transparent, c.position(technique_passes(t).back()));
        EXPECT_GT(last_transparent, lighting);
        EXPECT_LT(last_transparent, exposure);
        EXPECT_EQ(c.runs("lens_warp"), warp);
        if (warp) {
          EXPECT_GT(c.position("lens_warp"), last_transparent);
          EXPECT_LT(c.position("lens_warp"), exposure);
        }
        // The atmosphere's tables run on a first frame, and only with the atmosphere.
        EXPECT_EQ(c.runs("atmosphere.transmittance"), l.mode == LightingMode::Atmosphere);
        EXPECT_EQ(c.any_runs_with_prefix("atmosphere."), l.mode == LightingMode::Atmosphere);
        const bool fast = l.sky == SkyPath::Fast && l.mode == LightingMode::Atmosphere;
        EXPECT_EQ(c.runs("fast_sky.sky_view"), fast);
        EXPECT_EQ(c.runs("fast_sky.aerial_perspective"), fast);
        if (fast) {
          EXPECT_LT(c.position("fast_sky.sky_view"), lighting);
          EXPECT_LT(c.position("fast_sky.aerial_perspective"), lighting);
        }
        // Every technique but the listed ones adds nothing.
        for (skyglass::Transparency other : k_techniques) {
          if (other == t) continue;
          EXPECT_FALSE(c.runs(technique_passes(other).front())) << technique_passes(other).front();
        }
      }
  EXPECT_EQ(modes, 30);
}

TEST_F(FrameGraphTest, AnOpaqueSceneHasNoTransparencyPass) {
  for (const Lighting& l : k_lightings) {
    SCOPED_TRACE(l.name);
    const Compiled c = compile(*opaque_, settings(l, skyglass::Transparency::LinkedList, false));
    EXPECT_FALSE(c.any_runs_with_prefix("transparency."));
    EXPECT_FALSE(c.any_runs_with_prefix("list."));
    EXPECT_TRUE(c.runs("lighting"));
  }
}

TEST_F(FrameGraphTest, TheFastPathProvesSkyVisibilityBeforeTheSkyView) {
  // 320x180 is well under the proof's pixel budget, and NoDevice has conditional rendering.
  const Compiled c = compile(*opaque_, settings(k_lightings[2], skyglass::Transparency::Forward, false));
  ASSERT_TRUE(c.runs("sky_visibility"));
  EXPECT_LT(c.position("gbuffer"), c.position("sky_visibility"));
  EXPECT_LT(c.position("sky_visibility"), c.position("fast_sky.sky_view"));
  const rg::RenderGraph& g = *c.graph;
  EXPECT_TRUE(g.passes()[g.find_pass("fast_sky.sky_view")].conditional());
  EXPECT_FALSE(g.passes()[g.find_pass("lighting")].conditional());
  FrameSettings forced = settings(k_lightings[2], skyglass::Transparency::Forward, false);
  forced.skip_hidden_sky = false;
  EXPECT_FALSE(compile(*opaque_, forced).runs("sky_visibility"));
}

// The sun's shadow is modelled only when it can fall: with shadows on and the
// sun up, cascade passes run before every node that lights a surface and each of
// those reads the atlas; with the sun 5 degrees down, or shadows off, no shadow
// pass is in the graph (the lighting reads a 1x1 stand-in).
TEST_F(FrameGraphTest, ShadowPassesRunOnlyWithShadowsOnAndTheSunUp) {
  const auto reads = [](const Compiled& c, std::string_view pass, std::string_view resource) {
    const rg::RenderGraph& g = *c.graph;
    const uint32_t r = g.find_resource(resource);
    for (const rg::AccessRecord& a : g.passes()[g.find_pass(pass)].accesses)
      if (a.resource == r && !a.write) return true;
    return false;
  };
  for (const Lighting& l : k_lightings) {
    SCOPED_TRACE(l.name);
    for (Renderer* r : {opaque_.get(), transparent_.get()}) {
      FrameSettings s = settings(l, skyglass::Transparency::LinkedList, false);
      s.shadows.enabled = true;
      s.sun_direction = glm::normalize(glm::vec3(0.3f, 0.8f, 0.4f));
      const Compiled lit = compile(*r, s);
      ASSERT_TRUE(lit.runs("shadow.cascade0"));
      EXPECT_LT(lit.position("shadow.cascade0"), lit.position("lighting"));
      EXPECT_TRUE(reads(lit, "lighting", "shadow.atlas"));
      if (r == transparent_.get()) {
        EXPECT_TRUE(reads(lit, "list.insert", "shadow.atlas"));
      }

      s.sun_direction = glm::normalize(glm::vec3(0.0f, -std::sin(glm::radians(5.0f)), 1.0f));
      const Compiled night = compile(*r, s);
      EXPECT_FALSE(night.any_runs_with_prefix("shadow."));
      EXPECT_EQ(night.graph->find_resource("shadow.atlas"), rg::ImageHandle::k_invalid);
      EXPECT_TRUE(reads(night, "lighting", "shadow.none"));

      s.sun_direction = glm::normalize(glm::vec3(0.3f, 0.8f, 0.4f));
      s.shadows.enabled = false;
      EXPECT_FALSE(compile(*r, s).any_runs_with_prefix("shadow."));
    }
  }
}

// The barriers the compiler derives for the real frame: the G-buffer depth is
// tested and sampled read-only by the split lighting, and the readback copies
// the lit radiance after the last write to it.
TEST_F(FrameGraphTest, TheLightingReadsTheGbufferDepthReadOnly) {
  const Compiled c = compile(*opaque_, settings(k_lightings[1], skyglass::Transparency::Forward, false));
  const rg::RenderGraph& g = *c.graph;
  const uint32_t depth = g.find_resource("gbuffer.depth");
  const uint32_t lighting = g.find_pass("lighting");
  bool found = false;
  for (const rg::CompiledPass& p : c.compiled.order)
    if (p.pass == lighting)
      for (const rg::Barrier& b : p.barriers)
        if (b.resource == depth) {
          found = true;
          EXPECT_EQ(b.src.layout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
          EXPECT_EQ(b.dst.layout, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
          EXPECT_NE(b.dst.stages & VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0u);
        }
  EXPECT_TRUE(found) << "no barrier on gbuffer.depth before the lighting";
}

TEST_F(FrameGraphTest, TheDotDumpNamesEveryPassAndIsAcceptedByGraphviz) {
  const std::string dot = transparent_->graph_dot(settings(k_lightings[2], skyglass::Transparency::Wboit, true));
  for (const char* pass : {"gbuffer", "lighting", "transparency.wboit.composite", "lens_warp", "readback"})
    EXPECT_NE(dot.find(std::string("\"pass:") + pass + "\""), std::string::npos) << pass;
#ifdef SKYGLASS_DOT_EXECUTABLE
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "skyglass_frame_graph_test.dot";
  std::ofstream(file) << dot;
  const std::string command = std::string(SKYGLASS_DOT_EXECUTABLE) + " -Tsvg " + file.string() + " -o /dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::filesystem::remove(file);
#else
  GTEST_SKIP() << "Graphviz dot not found at configure time";
#endif
}

}  // namespace
}  // namespace skyglass::renderer
