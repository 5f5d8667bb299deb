// The disk cache of the precomputation (passes/atmosphere/lut_cache.hpp) in one
// test process: each "process" below is a fresh AtmosphereLuts + Executor +
// LutCache over one cache directory, so it starts with an empty pool like a new
// process would. Restored tables must be the computed ones bit for bit, restored
// stages must run no pass, and a partial recompute on top of restored tables must
// give what a cold precompute gives.
#include "tests/atmosphere/atmosphere_test_support.hpp"

#include "engine/core/context.hpp"
#include "rendergraph/executor/pass_context.hpp"

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <set>

namespace skyglass::test {
namespace {

namespace fs = std::filesystem;
using Names = std::set<std::string>;

bool is_precompute(const std::string& name) {
  return name.rfind("atmosphere.", 0) == 0 && name != "atmosphere.readback";
}

struct Outcome {
  Names executed;
  std::vector<std::string> restored, stored;
  pa::HostLuts tables;
  uint32_t orders = 0;
  bool orders_from_cache = false;
};

class Process {
 public:
  Process(core::Context& ctx, const fs::path& cache_dir) : ctx_(ctx), luts_(ctx), executor_(ctx) {
    if (!cache_dir.empty()) cache_ = std::make_unique<pa::LutCache>(ctx, pa::LutCacheOptions{cache_dir, 0});
  }
  Outcome run(const atmo::AtmosphereParameters& p, const atmo::LutSettings& s) {
    luts_.configure(p, s);
    pa::RunRequest request;
    request.read_tables = true;
    request.cache = cache_.get();
    const pa::PrecomputeRun r = pa::run_frame(ctx_, executor_, luts_, nullptr, request);
    Outcome out;
    for (const auto& pass : r.stats.passes)
      if (is_precompute(pass.name)) out.executed.insert(pass.name);
    out.restored = r.restored;
    out.stored = r.stored;
    out.tables = *r.tables;
    out.orders = r.orders;
    out.orders_from_cache = r.orders_from_cache;
    return out;
  }
  rg::Executor& executor() { return executor_; }

 private:
  core::Context& ctx_;
  pa::AtmosphereLuts luts_;
  rg::Executor executor_;
  std::unique_ptr<pa::LutCache> cache_;
};

void expect_identical(const pa::HostLuts& a, const pa::HostLuts& b) {
  const std::pair<const char*, const pa::HostTable*> pairs[][2] = {
      {{"transmittance", &a.transmittance}, {"", &b.transmittance}},
      {{"scattering", &a.scattering}, {"", &b.scattering}},
      {{"single_mie", &a.single_mie}, {"", &b.single_mie}},
      {{"irradiance", &a.irradiance}, {"", &b.irradiance}}};
  for (const auto& p : pairs) {
    const pa::HostTable& x = *p[0].second;
    const pa::HostTable& y = *p[1].second;
    ASSERT_EQ(x.rgba.size(), y.rgba.size()) << p[0].first;
    // NaN-safe and exact: the bytes, not the values.
    EXPECT_EQ(std::memcmp(x.rgba.data(), y.rgba.data(), x.rgba.size() * sizeof(float)), 0) << p[0].first;
  }
}

class AtmosphereLutCacheTest : public VulkanTest {
 protected:
  void SetUp() override {
    VulkanTest::SetUp();
    dir_ = fs::temp_directory_path() /
           ("skyglass-lutcache-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override {
    fs::remove_all(dir_);
    VulkanTest::TearDown();
  }
  fs::path dir_;
};

const Names k_base{"atmosphere.transmittance", "atmosphere.direct_irradiance", "atmosphere.single_scattering"};
const Names k_multiple{"atmosphere.scattering_density.2", "atmosphere.indirect_irradiance.2",
                       "atmosphere.multiple_scattering.2"};

Names all_of(const Names& a, const Names& b) {
  Names n = a;
  n.insert(b.begin(), b.end());
  return n;
}

TEST_F(AtmosphereLutCacheTest, RestoredStagesRunNoPassAndHoldTheComputedBytes) {
  const atmo::LutSettings s = small_lut_settings(2);
  Outcome cold;
  {
    Process first(ctx(), dir_);
    cold = first.run(atmo::earth(), s);
  }
  EXPECT_EQ(cold.executed, all_of(k_base, k_multiple));
  EXPECT_EQ(cold.stored, (std::vector<std::string>{"atmosphere.base", "atmosphere.multiple"}));
  EXPECT_TRUE(cold.restored.empty());

  Process second(ctx(), dir_);
  const Outcome warm = second.run(atmo::earth(), s);
  EXPECT_TRUE(warm.executed.empty()) << *warm.executed.begin();
  EXPECT_EQ(warm.restored, (std::vector<std::string>{"atmosphere.base", "atmosphere.multiple"}));
  EXPECT_TRUE(warm.stored.empty());
  expect_identical(cold.tables, warm.tables);

  // The next frame of the same process: the in-process cache, nothing read again.
  const Outcome again = second.run(atmo::earth(), s);
  EXPECT_TRUE(again.executed.empty());
  EXPECT_TRUE(again.restored.empty());
  EXPECT_TRUE(again.stored.empty());
}

TEST_F(AtmosphereLutCacheTest, NewAlbedoOnRestoredTablesMatchesAColdPrecompute) {
  const atmo::LutSettings s = small_lut_settings(2);
  atmo::AtmosphereParameters bright = atmo::earth();
  bright.ground_albedo = {0.4, 0.4, 0.4};
  Outcome earth_cold;
  {
    Process first(ctx(), dir_);
    earth_cold = first.run(atmo::earth(), s);
  }
  Process second(ctx(), dir_);
  const Outcome partial = second.run(bright, s);
  EXPECT_EQ(partial.executed, k_multiple);  // single scattering came from the disk
  EXPECT_EQ(partial.restored, std::vector<std::string>{"atmosphere.base"});
  EXPECT_EQ(partial.stored, std::vector<std::string>{"atmosphere.multiple"});

  Process reference(ctx(), {});
  const Outcome bright_cold = reference.run(bright, s);
  EXPECT_EQ(bright_cold.executed, all_of(k_base, k_multiple));
  expect_identical(bright_cold.tables, partial.tables);

  // Back to the default Earth in the same process: its orders >= 2 come from the disk.
  const Outcome back = second.run(atmo::earth(), s);
  EXPECT_TRUE(back.executed.empty());
  EXPECT_EQ(back.restored, std::vector<std::string>{"atmosphere.multiple"});
  expect_identical(earth_cold.tables, back.tables);
}

TEST_F(AtmosphereLutCacheTest, MoreWavelengthsRoundTripEveryBand) {
  atmo::LutSettings s = small_lut_settings(2);
  s.wavelengths = 6;
  Outcome cold;
  {
    Process first(ctx(), dir_);
    cold = first.run(atmo::earth(), s);
  }
  const std::vector<std::string> stages{"atmosphere.transmittance",  "atmosphere.band0.base",
                                        "atmosphere.band0.multiple", "atmosphere.band1.base",
                                        "atmosphere.band1.multiple", "atmosphere.projection"};
  EXPECT_EQ(cold.stored, stages);
  Process second(ctx(), dir_);
  const Outcome warm = second.run(atmo::earth(), s);
  EXPECT_TRUE(warm.executed.empty()) << *warm.executed.begin();
  EXPECT_EQ(warm.restored, stages);
  expect_identical(cold.tables, warm.tables);
}

TEST_F(AtmosphereLutCacheTest, AdaptiveOrderCountIsKeptToo) {
  atmo::LutSettings s = small_lut_settings(2);
  s.adaptive = true;
  s.epsilon = 0.05;
  s.max_orders = 5;
  Outcome cold;
  {
    Process first(ctx(), dir_);
    cold = first.run(atmo::earth(), s);
  }
  EXPECT_FALSE(cold.orders_from_cache);
  ASSERT_GE(cold.orders, 2u);
  Process second(ctx(), dir_);
  const Outcome warm = second.run(atmo::earth(), s);
  EXPECT_TRUE(warm.orders_from_cache);
  EXPECT_EQ(warm.orders, cold.orders);
  EXPECT_TRUE(warm.executed.empty()) << *warm.executed.begin();
  expect_identical(cold.tables, warm.tables);
}

TEST_F(AtmosphereLutCacheTest, DifferentTableSizesDoNotShareEntries) {
  Process first(ctx(), dir_);
  first.run(atmo::earth(), small_lut_settings(2));
  atmo::LutSettings fp32 = small_lut_settings(2, true);
  Process second(ctx(), dir_);
  const Outcome r = second.run(atmo::earth(), fp32);
  // fp32 scattering: new single scattering, new orders (transmittance's own key
  // is unchanged, but it is stored with the stage it belongs to).
  EXPECT_TRUE(r.restored.empty());
  EXPECT_EQ(r.executed, all_of(k_base, k_multiple));
}

// A file that passes its checksum but holds other tables than the graph's (an
// older payload, another build's bug) is ignored like a damaged one and replaced.
TEST_F(AtmosphereLutCacheTest, AnEntryWithTheWrongTablesIsRecomputedAndReplaced) {
  const atmo::LutSettings s = small_lut_settings(2);
  std::string base_entry;
  {
    pa::AtmosphereLuts luts(ctx());
    luts.configure(atmo::earth(), s);
    rg::RenderGraph graph;
    luts.add(graph);
    pa::LutCache cache(ctx(), {dir_, 0});
    base_entry = cache.entry_name(luts.cache_stages(2).front(), graph);
    ASSERT_EQ(base_entry.rfind("atmosphere.base-", 0), 0u) << base_entry;
    const std::vector<std::byte> wrong(64, std::byte{1});
    ASSERT_TRUE(cache.files().put(base_entry, wrong));
  }
  Process first(ctx(), dir_);
  const Outcome r = first.run(atmo::earth(), s);
  EXPECT_EQ(r.executed, all_of(k_base, k_multiple));
  EXPECT_EQ(r.stored, (std::vector<std::string>{"atmosphere.base", "atmosphere.multiple"}));
  Process second(ctx(), dir_);
  const Outcome again = second.run(atmo::earth(), s);
  EXPECT_TRUE(again.executed.empty());
  expect_identical(r.tables, again.tables);
}

// Scratch images are valid for skipping only: a pass that reads one is caught.
TEST_F(AtmosphereLutCacheTest, ReadingSeededScratchIsALogicError) {
  rg::Executor executor(ctx());
  const rg::ImageDesc desc{4, 4, 1, 1, 1, VK_FORMAT_R32G32B32A32_SFLOAT};
  executor.pool().seed_scratch_image(rg::PersistentId("scratch"), desc, VK_IMAGE_USAGE_STORAGE_BIT);
  EXPECT_THROW(
      executor.pool().seed_image(rg::PersistentId("table"), desc, VK_IMAGE_USAGE_STORAGE_BIT,
                                 std::vector<std::byte>(4 * 4 * 16 - 1), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
      std::invalid_argument);
  rg::RenderGraph graph;
  const rg::ImageHandle scratch = graph.persistent_image(rg::PersistentId("scratch"), desc);
  struct Data {
    rg::ImageHandle in;
  };
  graph.add_pass<Data>(
      "reader", rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.in = b.read(scratch, rg::Access::Sampled, rg::Stage::Compute);
        b.set_side_effect();
      },
      [](const Data&, rg::PassContext&) {});
  const rg::CompileResult compiled = rg::compile(graph, executor.compile_context(graph));
  ASSERT_TRUE(compiled.ok()) << compiled.error_text();
  try {
    executor.execute(graph, *compiled.graph, rg::ExecuteOptions{});
    ADD_FAILURE() << "reading a seeded scratch image did not throw";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'reader' reads persistent image 'scratch'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skyglass::test
