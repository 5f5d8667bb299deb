// The atmosphere tables kept on disk across processes, end to end with the real
// `skyglass` executable and small tables: a second process runs no precompute
// pass and writes a bit-identical EXR; a new ground albedo recomputes only the
// orders >= 2; corrupt, truncated and foreign files are rejected and replaced;
// processes racing on one key leave valid files; a read-only cache serves.
// Every process runs with the validation layer (CTest's environment); each test
// has its own cache directory.
#include "engine/io/exr.hpp"
#include "tests/cli/process_support.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <regex>
#include <set>

namespace fs = std::filesystem;

namespace skyglass::test {
namespace {

const std::string k_small = "--scattering-size 8,16,8,4 --density-directions 4 --orders 2";
const std::string k_box = std::string(SKYGLASS_ASSET_DIR) + "/gltf/Box/glTF-Binary/Box.glb";
const std::regex k_precompute_pass(
    "\\n\\s*atmosphere\\.(transmittance|direct_irradiance|single_scattering|scattering_density\\.\\d|"
    "indirect_irradiance\\.\\d|multiple_scattering\\.\\d|irradiance_zero)\\s");

class LutCacheProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_test_dir("skyglass-lutcache-");
    cache_ = dir_ / "cache";
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(cache_, fs::perms::owner_all, ec);
    fs::remove_all(dir_, ec);
  }
  // `skyglass render` of the box at 64x36 with the small tables into OUT.exr.
  ProcessResult render(const std::string& out, const std::string& extra = "", const std::string& prefix = "") {
    return run_process(prefix + SKYGLASS_EXECUTABLE,
                       "render --scene " + scene_ + " --width 64 --height 36 --timings " + k_small + " --lut-cache " +
                           cache_.string() + " --out " + (dir_ / (out + ".exr")).string() + " " + extra,
                       dir_ / (out + ".log"));
  }
  // The first frame's timing block (the one that holds the precompute passes).
  static std::string first_frame(const std::string& output) {
    const size_t begin = output.find("first frame");
    const size_t end = output.find("timings at", output.find("timings at", begin) + 1);
    return begin == std::string::npos ? std::string() : output.substr(begin, end - begin);
  }
  static bool ran_precompute(const std::string& output) {
    return std::regex_search(first_frame(output), k_precompute_pass);
  }
  std::set<std::string> cache_files() const {
    std::set<std::string> names;
    std::error_code ec;
    for (fs::directory_iterator it(cache_, ec), end; !ec && it != end; it.increment(ec))
      names.insert(it->path().filename().string());
    return names;
  }
  fs::path cache_file(const std::string& stage) const {
    for (const std::string& n : cache_files())
      if (n.rfind(stage + "-", 0) == 0) return cache_ / n;
    return {};
  }
  void expect_same_image(const std::string& a, const std::string& b) const {
    const io::ExrImage x = io::read_exr(dir_ / (a + ".exr"));
    const io::ExrImage y = io::read_exr(dir_ / (b + ".exr"));
    ASSERT_EQ(x.rgba.size(), y.rgba.size());
    ASSERT_EQ(x.z.size(), y.z.size());
    EXPECT_EQ(std::memcmp(x.rgba.data(), y.rgba.data(), x.rgba.size() * sizeof(float)), 0) << a << " vs " << b;
    EXPECT_EQ(std::memcmp(x.z.data(), y.z.data(), x.z.size() * sizeof(float)), 0) << a << " vs " << b;
  }
  // Runs a command with the cache directory mounted (root) or made (others) read-only.
  std::string read_only_prefix() {
    if (::geteuid() != 0) {
      for (const auto& e : fs::directory_iterator(cache_)) fs::permissions(e.path(), fs::perms::owner_read);
      fs::permissions(cache_, fs::perms::owner_read | fs::perms::owner_exec);
      return "";
    }
    // Root writes through permissions: a read-only bind mount in a private mount namespace.
    const std::string mount = "unshare -m sh -c 'mount --bind " + cache_.string() + " " + cache_.string() +
                              " && mount -o remount,ro,bind " + cache_.string() + " && exec \"$0\" \"$@\"' ";
    const bool mounts = run_process(mount + "true", "", dir_ / "mount.log").exit_code == 0;
    const bool refused = run_process(mount + "touch", (cache_ / "probe").string(), dir_ / "probe.log").exit_code != 0;
    if (!mounts || !refused || fs::exists(cache_ / "probe")) return "unavailable";
    return mount;
  }

  fs::path dir_, cache_;
  std::string scene_ = k_box;
};

TEST_F(LutCacheProcessTest, SecondProcessRunsNoPrecomputePassAndWritesTheSameImage) {
  const ProcessResult cold = render("cold");
  ASSERT_EQ(cold.exit_code, 0) << cold.output;
  EXPECT_TRUE(ran_precompute(cold.output)) << cold.output;
  EXPECT_NE(cold.output.find("computed and cached atmosphere.base, atmosphere.multiple"), std::string::npos)
      << cold.output;
  EXPECT_EQ(cache_files().size(), 2u);

  const ProcessResult warm = render("warm");
  ASSERT_EQ(warm.exit_code, 0) << warm.output;
  EXPECT_FALSE(ran_precompute(warm.output)) << warm.output;
  EXPECT_NE(warm.output.find("from the LUT cache atmosphere.base, atmosphere.multiple; computed and cached none"),
            std::string::npos)
      << warm.output;
  EXPECT_EQ(warm.output.find("warning"), std::string::npos) << warm.output;
  expect_same_image("cold", "warm");

  // The compiled graph shows it: every precompute pass is skipped (dotted).
  const ProcessResult graph = run_process(SKYGLASS_EXECUTABLE,
                                          "graph --scene " + scene_ + " --width 64 --height 36 " + k_small +
                                              " --lut-cache " + cache_.string() + " --dot " + (dir_ / "g.dot").string(),
                                          dir_ / "graph.log");
  ASSERT_EQ(graph.exit_code, 0) << graph.output;
  const std::string dot = [&] {
    std::ifstream f(dir_ / "g.dot");
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }();
  for (const char* pass :
       {"atmosphere.transmittance", "atmosphere.single_scattering", "atmosphere.multiple_scattering.2"})
    EXPECT_TRUE(
        std::regex_search(dot, std::regex(std::string("style=dotted, label=\"") + pass + "\\\\n\\(cached, skipped")))
        << pass << "\n"
        << dot;

  // Off: the precompute runs again and nothing is read.
  const ProcessResult off = render("off", "--lut-cache off");
  ASSERT_EQ(off.exit_code, 0) << off.output;
  EXPECT_TRUE(ran_precompute(off.output)) << off.output;
  expect_same_image("cold", "off");
}

TEST_F(LutCacheProcessTest, NewGroundAlbedoRecomputesOnlyTheHigherOrders) {
  ASSERT_EQ(render("earth").exit_code, 0);
  const fs::path base = cache_file("atmosphere.base");
  ASSERT_FALSE(base.empty());
  const auto inode = [](const fs::path& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 ? st.st_ino : ino_t(0);
  };
  const ino_t base_inode = inode(base);  // a rewrite renames a new file (a new inode) over it
  {
    std::ofstream f(dir_ / "albedo.json");
    f << R"({"skyglass_scene": 1, "models": {"box": ")" << k_box
      << R"("}, "instances": [{"model": "box"}], "views": [{"name": "v", "position": [2, 1.5, 3], "look_at": [0, 0, 0]}],
            "atmosphere": {"ground_albedo": 0.4}})";
  }
  scene_ = (dir_ / "albedo.json").string();
  const ProcessResult r = render("albedo");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string first = first_frame(r.output);
  for (const char* skipped :
       {"atmosphere.transmittance ", "atmosphere.direct_irradiance ", "atmosphere.single_scattering "})
    EXPECT_EQ(first.find(skipped), std::string::npos) << skipped << " ran:\n" << first;
  for (const char* ran :
       {"atmosphere.scattering_density.2", "atmosphere.indirect_irradiance.2", "atmosphere.multiple_scattering.2"})
    EXPECT_NE(first.find(ran), std::string::npos) << ran << " did not run:\n" << first;
  EXPECT_NE(r.output.find("from the LUT cache atmosphere.base; computed and cached atmosphere.multiple"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(cache_files().size(), 3u);  // one base, two sets of higher orders
  EXPECT_EQ(inode(base), base_inode);   // not written again

  const ProcessResult again = render("albedo_again");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_FALSE(ran_precompute(again.output)) << again.output;
  expect_same_image("albedo", "albedo_again");
}

TEST_F(LutCacheProcessTest, CorruptTruncatedAndForeignFilesAreRejectedAndRecomputed) {
  ASSERT_EQ(render("cold").exit_code, 0);
  const fs::path base = cache_file("atmosphere.base"), multiple = cache_file("atmosphere.multiple");
  ASSERT_FALSE(base.empty());
  ASSERT_FALSE(multiple.empty());
  {  // corrupt: one payload bit flipped in the middle of the base tables
    std::fstream f(base, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(fs::file_size(base) / 2));
    char c = 0;
    f.read(&c, 1);
    f.seekp(std::streamoff(fs::file_size(base) / 2));
    c = char(c ^ 0x04);
    f.write(&c, 1);
  }
  fs::resize_file(multiple, fs::file_size(multiple) - 4096);              // truncated: a writer that died mid-copy
  { std::ofstream(cache_ / "notes.skycache") << "someone else's file"; }  // not an entry name we ask for
  const ProcessResult r = render("repaired");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(ran_precompute(r.output)) << r.output;
  EXPECT_NE(r.output.find(base.string() + " ignored: payload checksum mismatch"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(multiple.string() + " ignored: size mismatch"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("computed and cached atmosphere.base, atmosphere.multiple"), std::string::npos) << r.output;
  expect_same_image("cold", "repaired");

  // Foreign: another entry's (valid) file under this entry's name.
  fs::copy_file(base, multiple, fs::copy_options::overwrite_existing);
  const ProcessResult foreign = render("foreign");
  ASSERT_EQ(foreign.exit_code, 0) << foreign.output;
  EXPECT_NE(foreign.output.find(multiple.string() + " ignored: written for another entry"), std::string::npos)
      << foreign.output;
  EXPECT_NE(foreign.output.find("from the LUT cache atmosphere.base; computed and cached atmosphere.multiple"),
            std::string::npos)
      << foreign.output;
  expect_same_image("cold", "foreign");

  const ProcessResult clean = render("clean");
  ASSERT_EQ(clean.exit_code, 0) << clean.output;
  EXPECT_FALSE(ran_precompute(clean.output)) << clean.output;
  EXPECT_EQ(clean.output.find("warning"), std::string::npos) << clean.output;
  EXPECT_TRUE(fs::exists(cache_ / "notes.skycache"));  // never ours to touch
}

TEST_F(LutCacheProcessTest, ProcessesWritingTheSameKeyAtOnceLeaveValidFiles) {
  // Three `luts --into-cache` at once, all computing and writing the same two entries.
  std::string cmd;
  for (int i = 0; i < 3; ++i)
    cmd += std::string(SKYGLASS_EXECUTABLE) + " luts --into-cache " + k_small + " --lut-cache " + cache_.string() +
           " > " + (dir_ / ("luts" + std::to_string(i) + ".log")).string() + " 2>&1 & ";
  cmd += "wait";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (int i = 0; i < 3; ++i) {
    std::ifstream f(dir_ / ("luts" + std::to_string(i) + ".log"));
    std::stringstream s;
    s << f.rdbuf();
    EXPECT_EQ(s.str().find("warning"), std::string::npos) << s.str();
    EXPECT_EQ(s.str().find("error"), std::string::npos) << s.str();
  }
  EXPECT_EQ(cache_files().size(), 2u);  // one file per entry, no temporary left
  const ProcessResult r = render("after_race");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(ran_precompute(r.output)) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
}

TEST_F(LutCacheProcessTest, ReadOnlyCacheServesItsTablesAndOnlyWarnsWhenItCannotKeepNewOnes) {
  const ProcessResult fill = run_process(
      SKYGLASS_EXECUTABLE, "luts --into-cache " + k_small + " --lut-cache " + cache_.string(), dir_ / "fill.log");
  ASSERT_EQ(fill.exit_code, 0) << fill.output;
  EXPECT_NE(fill.output.find("wrote atmosphere.base, atmosphere.multiple"), std::string::npos) << fill.output;
  const ProcessResult cold = render("cold", "--lut-cache off");
  ASSERT_EQ(cold.exit_code, 0) << cold.output;

  const std::string prefix = read_only_prefix();
  if (prefix == "unavailable") GTEST_SKIP() << "no way to make a read-only directory here (root without mount)";
  const ProcessResult warm = render("warm", "", prefix);
  ASSERT_EQ(warm.exit_code, 0) << warm.output;
  EXPECT_FALSE(ran_precompute(warm.output)) << warm.output;
  EXPECT_EQ(warm.output.find("warning"), std::string::npos) << warm.output;
  expect_same_image("cold", "warm");

  // Tables it cannot keep: computed, one warning, the render succeeds.
  const ProcessResult other = render("other", "--visibility-km 20", prefix);
  ASSERT_EQ(other.exit_code, 0) << other.output;
  EXPECT_TRUE(ran_precompute(other.output)) << other.output;
  EXPECT_NE(other.output.find("cannot be written"), std::string::npos) << other.output;
  EXPECT_TRUE(fs::exists(dir_ / "other.exr"));
  EXPECT_EQ(cache_files().size(), 2u);
}

TEST_F(LutCacheProcessTest, BadCacheOptionsAreUsageErrors) {
  EXPECT_EQ(run_process(SKYGLASS_EXECUTABLE, "luts --into-cache --lut-cache off", dir_ / "a.log").exit_code, 2);
  EXPECT_EQ(run_process(SKYGLASS_EXECUTABLE, "luts", dir_ / "b.log").exit_code, 2);
  EXPECT_EQ(run_process(SKYGLASS_EXECUTABLE, "render --scene " + k_box + " --out x.exr --lut-cache", dir_ / "c.log")
                .exit_code,
            2);
  const ProcessResult bad_limit =
      run_process("SKYGLASS_LUT_CACHE_MAX_MIB=lots " + std::string(SKYGLASS_EXECUTABLE),
                  "luts --into-cache " + k_small + " --lut-cache " + cache_.string(), dir_ / "d.log");
  EXPECT_EQ(bad_limit.exit_code, 1) << bad_limit.output;
  EXPECT_NE(bad_limit.output.find("SKYGLASS_LUT_CACHE_MAX_MIB='lots'"), std::string::npos) << bad_limit.output;
}

}  // namespace
}  // namespace skyglass::test
