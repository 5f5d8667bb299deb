#include "engine/io/file_cache.hpp"

#include "engine/io/atomic_write.hpp"
#include "engine/io/io_error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace skyglass::io {
namespace {

constexpr char k_magic[8] = {'S', 'K', 'Y', 'C', 'A', 'C', 'H', 'E'};

// The file: this header, the entry's name, then the payload. The name is stored
// so that a file copied or renamed onto another entry's name is recognised.
struct Header {
  char magic[8];
  uint32_t layout_version;
  uint32_t name_bytes;
  uint64_t payload_bytes;
  uint64_t payload_checksum;
  uint64_t header_checksum;  ///< over the fields above and the name
};
static_assert(sizeof(Header) == 40);

uint64_t header_checksum(const Header& h, const std::string& name) {
  std::vector<std::byte> bytes(offsetof(Header, header_checksum) + name.size());
  std::memcpy(bytes.data(), &h, offsetof(Header, header_checksum));
  std::memcpy(bytes.data() + offsetof(Header, header_checksum), name.data(), name.size());
  return checksum64(bytes);
}

bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > 200 || name.front() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
           c == '-';
  });
}

// An open file descriptor, closed on scope exit.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string errno_text(int err) {
  return std::error_code(err, std::generic_category()).message();
}

// Reads exactly `n` bytes; false at an early end of file. Throws IoError on a read error.
bool read_exact(int fd, void* out, size_t n, const std::filesystem::path& path) {
  auto* p = static_cast<char*>(out);
  while (n > 0) {
    const ssize_t got = ::read(fd, p, n);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw IoError("cannot read " + path.string() + ": " + errno_text(errno));
    }
    if (got == 0) return false;
    p += got;
    n -= size_t(got);
  }
  return true;
}

}  // namespace

uint64_t checksum64(std::span<const std::byte> data) {
  uint64_t h = 0xcbf29ce484222325ull;
  size_t i = 0;
  for (; i + 8 <= data.size(); i += 8) {
    uint64_t word = 0;
    std::memcpy(&word, data.data() + i, 8);
    h = (h ^ word) * 0x100000001b3ull;
    h ^= h >> 29;  // mixes the high bits down: a word-wise FNV otherwise barely spreads them
  }
  for (; i < data.size(); ++i) h = (h ^ uint64_t(data[i])) * 0x100000001b3ull;
  return h;
}

FileCache::FileCache(std::filesystem::path dir, uint64_t max_bytes, std::function<void(const std::string&)> warn)
    : dir_(std::move(dir)), max_bytes_(max_bytes), warn_(std::move(warn)) {
  if (dir_.empty()) throw std::invalid_argument("FileCache: the cache directory must not be empty");
}

std::filesystem::path FileCache::path_of(const std::string& name) const {
  if (!valid_name(name))
    throw std::invalid_argument("FileCache: entry name '" + name +
                                "' must be 1-200 letters, digits, '.', '_' or '-' and not start with '.'");
  return dir_ / (name + k_extension);
}

void FileCache::warn(const std::string& message) {
  if (warn_)
    warn_(message);
  else
    std::fprintf(stderr, "[skyglass] warning: %s\n", message.c_str());
}

std::optional<std::vector<std::byte>> FileCache::get(const std::string& name) {
  const std::filesystem::path path = path_of(name);
  std::vector<std::byte> payload;
  std::string problem;
  try {
    const Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (fd.get() < 0) {
      if (errno == ENOENT) return std::nullopt;
      throw IoError("cannot read " + path.string() + ": " + errno_text(errno));
    }
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0) throw IoError("cannot read " + path.string() + ": " + errno_text(errno));
    const uint64_t size = uint64_t(st.st_size);
    Header h{};
    std::string stored(name.size(), '\0');
    if (size < sizeof h || !read_exact(fd.get(), &h, sizeof h, path))
      problem = "truncated (" + std::to_string(size) + " bytes, shorter than the header)";
    else if (std::memcmp(h.magic, k_magic, sizeof k_magic) != 0)
      problem = "not a Skyglass cache file";
    else if (h.layout_version != k_layout_version)
      problem = "cache file layout version " + std::to_string(h.layout_version) + ", this build reads " +
                std::to_string(k_layout_version);
    else if (h.name_bytes != name.size() || !read_exact(fd.get(), stored.data(), stored.size(), path) || stored != name)
      problem = "written for another entry (renamed or copied file)";
    else if (header_checksum(h, name) != h.header_checksum)
      problem = "header checksum mismatch";
    else if (size - sizeof h - name.size() != h.payload_bytes)
      problem = "size mismatch: " + std::to_string(size - sizeof h - name.size()) + " payload bytes, the header says " +
                std::to_string(h.payload_bytes) + " (truncated?)";
    else {
      // One read straight into the result: the tables are tens of MiB.
      payload.resize(size_t(h.payload_bytes));
      if (!read_exact(fd.get(), payload.data(), payload.size(), path))
        problem = "truncated while reading";
      else if (checksum64(payload) != h.payload_checksum)
        problem = "payload checksum mismatch (corrupt file)";
    }
  } catch (const IoError& e) {
    problem = e.what();
  }
  if (!problem.empty()) {
    if (rejected_.insert(path.string()).second)
      warn("cache file " + path.string() + " ignored: " + problem + "; recomputing it");
    return std::nullopt;
  }
  // Least recently used = oldest modification time: a hit refreshes it (best
  // effort: a read-only cache keeps its times).
  std::error_code ec;
  std::filesystem::last_write_time(path, std::filesystem::file_time_type::clock::now(), ec);
  return payload;
}

bool FileCache::put(const std::string& name, std::span<const std::byte> payload) {
  const std::filesystem::path path = path_of(name);
  if (!writable_) return false;
  Header h{};
  std::memcpy(h.magic, k_magic, sizeof k_magic);
  h.layout_version = k_layout_version;
  h.name_bytes = uint32_t(name.size());
  h.payload_bytes = payload.size();
  h.payload_checksum = checksum64(payload);
  h.header_checksum = header_checksum(h, name);
  try {
    write_file_atomic(path, [&](const std::filesystem::path& tmp) {
      std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
      f.write(reinterpret_cast<const char*>(&h), sizeof h);
      f.write(name.data(), std::streamsize(name.size()));
      f.write(reinterpret_cast<const char*>(payload.data()), std::streamsize(payload.size()));
      f.flush();
      if (!f) throw IoError("cannot write " + tmp.string() + " (disk full?)");
    });
  } catch (const std::exception& e) {
    writable_ = false;
    warn(std::string("cache directory ") + dir_.string() + " cannot be written (" + e.what() +
         "); continuing without storing new entries");
    return false;
  }
  evict(path);
  return true;
}

void FileCache::evict(const std::filesystem::path& keep) {
  struct Entry {
    std::filesystem::file_time_type time;
    uint64_t bytes;
    std::filesystem::path path;
  };
  std::vector<Entry> entries;
  uint64_t total = 0;
  std::error_code ec;
  const auto now = std::filesystem::file_time_type::clock::now();
  for (std::filesystem::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::filesystem::path& p = it->path();
    const std::string file = p.filename().string();
    std::error_code e;
    const auto time = std::filesystem::last_write_time(p, e);
    if (e) continue;
    // Temporary files of writers that died before their rename (write_file_atomic's
    // names); an hour is far longer than any write takes.
    if (file.front() == '.' && file.find(std::string(k_extension) + ".tmp-") != std::string::npos) {
      if (now - time > std::chrono::hours(1)) std::filesystem::remove(p, e);
      continue;
    }
    if (p.extension() != k_extension || !it->is_regular_file(e)) continue;  // not ours: never touched
    const uint64_t bytes = it->file_size(e);
    if (e) continue;
    total += bytes;
    entries.push_back({time, bytes, p});
  }
  if (max_bytes_ == 0 || total <= max_bytes_) return;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.time < b.time; });
  for (const Entry& e : entries) {
    if (total <= max_bytes_) break;
    if (e.path == keep) continue;
    std::error_code rm;
    // Another process may hold it open: POSIX keeps its data until it closes it.
    if (std::filesystem::remove(e.path, rm) || !rm) total -= e.bytes;
  }
}

}  // namespace skyglass::io
