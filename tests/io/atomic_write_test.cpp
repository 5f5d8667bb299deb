#include "engine/io/atomic_write.hpp"
#include "engine/io/io_error.hpp"
#include "scratch_dir.hpp"

namespace {

using namespace skyglass::io;
using skyglass::io::test::ScratchDir;
using skyglass::io::test::slurp;

void write_text(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(AtomicWrite, WritesAndLeavesNoTemporary) {
  ScratchDir dir;
  const auto path = dir / "out.txt";
  write_file_atomic(path, [](const std::filesystem::path& tmp) { write_text(tmp, "hello"); });
  EXPECT_EQ(slurp(path), "hello");
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(AtomicWrite, TemporaryIsInTheSameDirectoryAndNotTheTarget) {
  ScratchDir dir;
  const auto path = dir / "out.txt";
  write_file_atomic(path, [&](const std::filesystem::path& tmp) {
    EXPECT_EQ(tmp.parent_path(), path.parent_path());
    EXPECT_NE(tmp, path);
    EXPECT_FALSE(std::filesystem::exists(path));
    write_text(tmp, "x");
  });
}

TEST(AtomicWrite, ThrowingWriterLeavesNoFile) {
  ScratchDir dir;
  const auto path = dir / "out.txt";
  EXPECT_THROW(write_file_atomic(path,
                                 [](const std::filesystem::path& tmp) {
                                   write_text(tmp, "half a fi");
                                   throw std::runtime_error("writer failed");
                                 }),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(dir.entries(), 0u);
}

TEST(AtomicWrite, ThrowingWriterKeepsTheOldFile) {
  ScratchDir dir;
  const auto path = dir / "out.txt";
  write_text(path, "old contents");
  try {
    write_file_atomic(path, [](const std::filesystem::path& tmp) {
      write_text(tmp, "new");
      throw IoError("disk full (simulated)");
    });
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), "disk full (simulated)");  // rethrown unchanged
  }
  EXPECT_EQ(slurp(path), "old contents");
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(AtomicWrite, ReplacesExistingFile) {
  ScratchDir dir;
  const auto path = dir / "out.txt";
  write_text(path, "old");
  write_file_atomic(path, [](const std::filesystem::path& tmp) { write_text(tmp, "new"); });
  EXPECT_EQ(slurp(path), "new");
}

TEST(AtomicWrite, CreatesMissingDirectories) {
  ScratchDir dir;
  const auto path = dir / "a/b/c/out.txt";
  write_file_atomic(path, [](const std::filesystem::path& tmp) { write_text(tmp, "deep"); });
  EXPECT_EQ(slurp(path), "deep");
}

TEST(AtomicWrite, UnwritableLocationNamesThePath) {
  const std::filesystem::path path = "/proc/skyglass_test.txt";
  try {
    write_file_atomic(path, [](const std::filesystem::path&) { FAIL() << "writer must not run"; });
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(AtomicWrite, DirectoryBlockedByAFile) {
  ScratchDir dir;
  write_text(dir / "file", "x");
  try {
    write_file_atomic(dir / "file/out.txt", [](const std::filesystem::path&) {});
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("file/out.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot create directory"), std::string::npos) << e.what();
  }
}

TEST(AtomicWrite, TargetIsADirectory) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "sub/inner");
  EXPECT_THROW(write_file_atomic(dir / "sub", [](const std::filesystem::path& tmp) { write_text(tmp, "x"); }), IoError);
  EXPECT_EQ(dir.entries(), 1u);  // only "sub": the temporary is gone
}

}  // namespace
