// FileCache: round trips, every kind of damaged file rejected (once) and
// recomputable, directories that cannot be written degrade to "no cache" with
// one warning, writers racing on one entry leave one valid file, and the size
// limit evicts the least recently used files (never someone else's).
#include "engine/io/file_cache.hpp"
#include "tests/io/scratch_dir.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <thread>

namespace skyglass::io::test {
namespace {

std::vector<std::byte> bytes(size_t n, uint8_t seed) {
  std::vector<std::byte> b(n);
  for (size_t i = 0; i < n; ++i) b[i] = std::byte(uint8_t(seed + i * 7));
  return b;
}

struct Warnings {
  std::vector<std::string> messages;
  std::function<void(const std::string&)> sink() {
    return [this](const std::string& m) { messages.push_back(m); };
  }
};

std::vector<char> file_bytes(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

void write_bytes(const std::filesystem::path& p, const std::vector<char>& b) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(b.data(), std::streamsize(b.size()));
}

TEST(FileCache, RoundTripAndMiss) {
  ScratchDir dir;
  Warnings w;
  FileCache cache(dir / "luts", 0, w.sink());
  EXPECT_FALSE(cache.get("a-0001"));  // the directory does not even exist yet
  const std::vector<std::byte> payload = bytes(100003, 5);
  ASSERT_TRUE(cache.put("a-0001", payload));
  const auto back = cache.get("a-0001");
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, payload);
  EXPECT_TRUE(w.messages.empty());
  // Nothing but the entry: the temporary file was renamed away.
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "luts")) {
    EXPECT_EQ(e.path().filename().string(), "a-0001.skycache");
    ++files;
  }
  EXPECT_EQ(files, 1u);
}

TEST(FileCache, RejectsBadNames) {
  ScratchDir dir;
  FileCache cache(dir.path(), 0);
  for (const char* bad : {"", "../escape", "a/b", ".hidden", "spa ce"})
    EXPECT_THROW(cache.get(bad), std::invalid_argument) << bad;
  EXPECT_THROW(FileCache("", 0), std::invalid_argument);
}

// Each damaged form is rejected, reported once, and a put() replaces it.
TEST(FileCache, RejectsCorruptTruncatedAndForeignFilesOnce) {
  ScratchDir dir;
  const std::vector<std::byte> payload = bytes(4096, 1);
  const auto damage = std::vector<std::pair<const char*, std::function<void(std::vector<char>&)>>>{
      {"flipped payload byte", [](std::vector<char>& b) { b[b.size() - 100] ^= 0x10; }},
      {"flipped header byte", [](std::vector<char>& b) { b[20] ^= 0x01; }},
      {"truncated payload", [](std::vector<char>& b) { b.pop_back(); }},
      {"truncated header", [](std::vector<char>& b) { b.resize(10); }},
      {"empty file", [](std::vector<char>& b) { b.clear(); }},
      {"extra bytes", [](std::vector<char>& b) { b.push_back('x'); }},
      {"foreign file", [](std::vector<char>& b) { b.assign(5000, 'z'); }},
  };
  for (const auto& [what, change] : damage) {
    Warnings w;
    FileCache cache(dir.path(), 0, w.sink());
    ASSERT_TRUE(cache.put("entry", payload));
    std::vector<char> b = file_bytes(cache.path_of("entry"));
    change(b);
    write_bytes(cache.path_of("entry"), b);
    EXPECT_FALSE(cache.get("entry")) << what;
    EXPECT_FALSE(cache.get("entry")) << what;
    ASSERT_EQ(w.messages.size(), 1u) << what;  // once, however often it is asked for
    EXPECT_NE(w.messages[0].find(cache.path_of("entry").string()), std::string::npos) << w.messages[0];
    EXPECT_EQ(cache.rejected().size(), 1u);
    ASSERT_TRUE(cache.put("entry", payload)) << what;  // the recomputed entry replaces it
    const auto back = cache.get("entry");
    ASSERT_TRUE(back) << what;
    EXPECT_EQ(*back, payload) << what;
  }
}

TEST(FileCache, RejectsAFileCopiedOntoAnotherEntrysName) {
  ScratchDir dir;
  Warnings w;
  FileCache cache(dir.path(), 0, w.sink());
  ASSERT_TRUE(cache.put("first", bytes(64, 1)));
  std::filesystem::copy_file(cache.path_of("first"), cache.path_of("second"));
  EXPECT_FALSE(cache.get("second"));
  ASSERT_EQ(w.messages.size(), 1u);
  EXPECT_NE(w.messages[0].find("another entry"), std::string::npos) << w.messages[0];
  EXPECT_TRUE(cache.get("first"));
}

TEST(FileCache, UnwritableDirectoryWarnsOnceAndKeepsWorking) {
  ScratchDir dir;
  { std::ofstream(dir / "not-a-dir") << "x"; }
  Warnings w;
  FileCache cache(dir / "not-a-dir" / "luts", 0, w.sink());  // cannot be created: its parent is a file
  EXPECT_FALSE(cache.put("a", bytes(10, 1)));
  EXPECT_FALSE(cache.put("b", bytes(10, 2)));
  EXPECT_FALSE(cache.writable());
  ASSERT_EQ(w.messages.size(), 1u);
  EXPECT_NE(w.messages[0].find("cannot be written"), std::string::npos) << w.messages[0];
  EXPECT_FALSE(cache.get("a"));
}

// Root writes through directory permissions: then the reader runs in a child
// process as nobody (the directory stays readable, not writable, for it).
TEST(FileCache, ReadOnlyDirectoryStillServesItsFiles) {
  ScratchDir dir;
  const std::vector<std::byte> kept = bytes(256, 3);
  {
    FileCache writer(dir / "ro", 0);
    ASSERT_TRUE(writer.put("kept", kept));
  }
  namespace fs = std::filesystem;
  fs::permissions(dir.path(), fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
  fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                  fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  // 0 = served its file, refused the write with exactly one warning.
  const auto check = [&]() -> int {
    int warnings = 0;
    FileCache cache(dir / "ro", 0, [&](const std::string&) { ++warnings; });
    const auto back = cache.get("kept");
    if (!back || *back != kept) return 1;
    if (cache.put("new", bytes(16, 4)) || cache.put("newer", bytes(16, 5))) return 2;
    if (warnings != 1 || cache.writable()) return 3;
    return fs::exists(dir / "ro" / "new.skycache") ? 4 : 0;
  };
  int result = 0;
  if (::geteuid() != 0) {
    result = check();
  } else {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(10);
      ::_exit(check());
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    result = WEXITSTATUS(status);
  }
  EXPECT_EQ(result, 0) << "1: not served, 2: a write succeeded, 3: not one warning, 4: a file appeared, "
                          "10: cannot become nobody";
  fs::permissions(dir / "ro", fs::perms::owner_all);
}

// Writers racing on one entry (threads here; cli.LutCache* races processes):
// every reader sees either no file or a whole valid one, and one remains.
TEST(FileCache, RacingWritersLeaveOneValidFile) {
  ScratchDir dir;
  const std::vector<std::byte> payload = bytes(1 << 20, 9);
  std::vector<std::thread> threads;
  std::atomic<int> bad_reads{0}, failed_puts{0};
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      FileCache cache(dir.path(), 0, [&](const std::string&) { ++bad_reads; });
      for (int i = 0; i < 5; ++i) {
        if (!cache.put("same", payload)) ++failed_puts;
        const auto back = cache.get("same");
        if (!back || *back != payload) ++bad_reads;
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(bad_reads.load(), 0);
  EXPECT_EQ(failed_puts.load(), 0);
  FileCache cache(dir.path(), 0);
  const auto back = cache.get("same");
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, payload);
  EXPECT_EQ(dir.entries(), 1u);  // no temporary file left behind
}

TEST(FileCache, EvictsLeastRecentlyUsedBeyondTheLimitAndLeavesOtherFilesAlone) {
  ScratchDir dir;
  const size_t n = 10000;
  FileCache cache(dir.path(), 3 * (n + 200), {});  // room for three entries with their headers
  { std::ofstream(dir / "README") << "not a cache file"; }
  const auto age = [&](const std::string& name, int seconds_ago) {
    std::filesystem::last_write_time(cache.path_of(name),
                                     std::filesystem::file_time_type::clock::now() - std::chrono::seconds(seconds_ago));
  };
  ASSERT_TRUE(cache.put("a", bytes(n, 1)));
  ASSERT_TRUE(cache.put("b", bytes(n, 2)));
  ASSERT_TRUE(cache.put("c", bytes(n, 3)));
  age("a", 300);
  age("b", 200);
  age("c", 100);
  ASSERT_TRUE(cache.get("a"));  // a hit makes "a" the most recently used
  ASSERT_TRUE(cache.put("d", bytes(n, 4)));
  EXPECT_TRUE(std::filesystem::exists(cache.path_of("a")));
  EXPECT_FALSE(std::filesystem::exists(cache.path_of("b")));  // the least recently used
  EXPECT_TRUE(std::filesystem::exists(cache.path_of("c")));
  EXPECT_TRUE(std::filesystem::exists(cache.path_of("d")));
  EXPECT_TRUE(std::filesystem::exists(dir / "README"));
}

TEST(FileCache, RemovesOnlyStaleTemporaryFiles) {
  ScratchDir dir;
  FileCache cache(dir.path(), 1 << 20, {});
  const auto stale = dir / ".x.skycache.tmp-1-0-1";
  const auto fresh = dir / ".y.skycache.tmp-2-0-2";
  { std::ofstream(stale) << "half"; }
  { std::ofstream(fresh) << "half"; }
  std::filesystem::last_write_time(stale, std::filesystem::file_time_type::clock::now() - std::chrono::hours(2));
  ASSERT_TRUE(cache.put("z", bytes(16, 1)));
  EXPECT_FALSE(std::filesystem::exists(stale));  // a writer that died long ago
  EXPECT_TRUE(std::filesystem::exists(fresh));   // may be a writer at work right now
}

TEST(FileCache, ChecksumSeesEveryByte) {
  std::vector<std::byte> a = bytes(37, 0);
  const uint64_t h = checksum64(a);
  for (size_t i = 0; i < a.size(); ++i) {
    std::vector<std::byte> b = a;
    b[i] ^= std::byte{0x80};
    EXPECT_NE(checksum64(b), h) << i;
  }
}

}  // namespace
}  // namespace skyglass::io::test
