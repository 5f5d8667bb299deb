#include "engine/io/atomic_write.hpp"

#include "engine/io/io_error.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <random>
#include <string>
#include <system_error>

namespace skyglass::io {
namespace {

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

// Creates an empty, uniquely named file next to `path` and returns its name.
// O_EXCL makes the name ours even if another process picks the same one.
std::filesystem::path reserve_temp(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  thread_local std::mt19937 rng{std::random_device{}()};
  const std::filesystem::path dir = path.parent_path();
  for (int attempt = 0; attempt < 16; ++attempt) {
    // Appended piece by piece: GCC 12 at -O3 (Release) reports a false -Wrestrict in
    // the inlined `"." + std::string` (operator+ of a literal and a temporary).
    std::string name = ".";
    name += path.filename().string();
    name += ".tmp-";
    name += std::to_string(::getpid());
    name += '-';
    name += std::to_string(counter++);
    name += '-';
    name += std::to_string(rng() % 100000u);
    const std::filesystem::path tmp = dir / name;
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return tmp;
    }
    if (errno != EEXIST)
      throw IoError("cannot write " + path.string() + ": cannot create a file in " +
                    (dir.empty() ? std::string(".") : dir.string()) + ": " + errno_text(errno));
  }
  throw IoError("cannot write " + path.string() + ": no free temporary file name");
}

// Flushes the file's data to the disk, so the rename cannot expose an empty
// file after a power loss.
void sync_file(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot write " + path.string() + ": temporary file vanished: " + errno_text(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw IoError("cannot write " + path.string() + ": fsync failed: " + errno_text(err));
}

// Makes the rename itself durable. Best effort: some file systems refuse
// fsync on directories, and the data is already safe.
void sync_dir(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path,
                       const std::function<void(const std::filesystem::path& tmp)>& writer) {
  if (path.empty() || !path.has_filename()) throw IoError("cannot write '" + path.string() + "': not a file name");
  const std::filesystem::path dir = path.parent_path();
  if (!dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw IoError("cannot write " + path.string() + ": cannot create directory " + dir.string() + ": " + ec.message());
  }

  const std::filesystem::path tmp = reserve_temp(path);
  try {
    writer(tmp);
    sync_file(tmp, path);
    if (::rename(tmp.c_str(), path.c_str()) != 0)
      throw IoError("cannot write " + path.string() + ": rename from " + tmp.filename().string() +
                    " failed: " + errno_text(errno));
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  sync_dir(dir);
}

}  // namespace skyglass::io
