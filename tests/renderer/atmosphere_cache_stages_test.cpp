// AtmosphereLuts::cache_stages() against the graph add() declares, on a
// core::NoDevice context: every pass and table a LUT-cache stage names is one
// the precomputation's nodes declared (both take their names from
// PrecomputationNames), for one order, several, and several bands of
// wavelengths. A stage naming anything else would never be restored.
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/core/context.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "rendergraph/graph.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace {

using namespace skyglass;
using passes::atmosphere::AtmosphereLuts;
using passes::atmosphere::CacheStage;

struct Declared {
  std::set<rg::PersistentId> passes, resources;  ///< cache ids and persistent ids
};

Declared declare(AtmosphereLuts& luts, atmosphere::LutSettings settings) {
  luts.configure(atmosphere::earth(), settings);
  rg::RenderGraph graph;
  luts.add(graph, settings.orders);
  Declared d;
  for (const auto& p : graph.passes())
    if (p.cache_id) d.passes.insert(*p.cache_id);
  for (const auto& r : graph.resources())
    if (r.persistent_id) d.resources.insert(*r.persistent_id);
  return d;
}

void expect_stages_match(const std::vector<CacheStage>& stages, const Declared& d) {
  std::set<std::string> stage_names;
  for (const CacheStage& s : stages) {
    EXPECT_TRUE(stage_names.insert(s.name).second) << "two stages called " << s.name;
    EXPECT_FALSE(s.passes.empty()) << s.name;
    for (const rg::PersistentId& p : s.passes)
      EXPECT_TRUE(d.passes.count(p)) << s.name << " names cached pass " << p.name();
    for (const auto* ids : {&s.tables, &s.scratch})
      for (const rg::PersistentId& t : *ids)
        EXPECT_TRUE(d.resources.count(t)) << s.name << " names persistent table " << t.name();
  }
}

TEST(AtmosphereCacheStages, NameOnlyWhatThePrecomputationDeclares) {
  core::Context ctx{core::NoDevice{}};
  AtmosphereLuts luts(ctx);
  for (const uint32_t orders : {1u, 2u, 4u}) {
    atmosphere::LutSettings s = atmosphere::LutSettings::fast();
    s.orders = orders;
    const Declared d = declare(luts, s);
    const std::vector<CacheStage> stages = luts.cache_stages(orders);
    ASSERT_EQ(stages.size(), 2u) << orders;  // single scattering, then the orders >= 2
    expect_stages_match(stages, d);
    // Every cached pass of the precomputation belongs to a stage.
    size_t staged = 0;
    for (const CacheStage& st : stages) staged += st.passes.size();
    EXPECT_EQ(staged, orders == 1 ? 4u : 3u + 3u * (orders - 1)) << orders;
  }
}

TEST(AtmosphereCacheStages, BandsOfWavelengthsHaveTheirOwnStagesAndTheProjection) {
  core::Context ctx{core::NoDevice{}};
  AtmosphereLuts luts(ctx);
  atmosphere::LutSettings s = atmosphere::LutSettings::fast();
  s.orders = 2;
  s.wavelengths = 6;  // two bands
  const Declared d = declare(luts, s);
  const std::vector<CacheStage> stages = luts.cache_stages(2);
  ASSERT_EQ(stages.size(), 1u + 2u * 2u + 1u);  // transmittance, two stages per band, projection
  EXPECT_EQ(stages.front().name, "atmosphere.transmittance");
  EXPECT_EQ(stages.back().name, "atmosphere.projection");
  expect_stages_match(stages, d);
}

}  // namespace
