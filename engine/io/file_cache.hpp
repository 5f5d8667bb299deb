// A directory of checksummed cache files shared by processes: what one process
// computed (the atmosphere tables) is read back by the next instead of being
// computed again. Built for sharing: every write is a temporary file renamed into
// place, so a reader sees a whole file or none; a file that fails its size or
// checksum check is reported once and treated as missing; a directory that cannot
// be written (read-only, full disk) turns writes off with one warning and never
// fails the caller; the total size is kept under a limit by evicting the least
// recently used files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

namespace skyglass::io {

class FileCache {
 public:
  static constexpr const char* k_extension = ".skycache";
  /// Version of the file layout (header below); a file of another version is rejected.
  static constexpr uint32_t k_layout_version = 1;

  /// `dir` need not exist (the first write creates it). `max_bytes` bounds the
  /// total size of the cache files; 0 = no bound. `warn` receives each warning
  /// (default: one line on stderr).
  FileCache(std::filesystem::path dir, uint64_t max_bytes, std::function<void(const std::string&)> warn = {});

  /// The payload stored under `name` (letters, digits, '.', '_', '-'; at most 200
  /// characters; std::invalid_argument otherwise), or nullopt when there is none
  /// or the file is damaged (truncated, wrong checksum, written for another name
  /// or by another program; reported once per file). A hit marks the file as
  /// recently used where the directory allows it.
  std::optional<std::vector<std::byte>> get(const std::string& name);
  /// Stores `payload` under `name` atomically. false (with one warning per
  /// process) when the directory cannot be written; later puts are then skipped.
  /// Evicts least recently used files beyond the size limit afterwards.
  bool put(const std::string& name, std::span<const std::byte> payload);

  const std::filesystem::path& directory() const { return dir_; }
  uint64_t max_bytes() const { return max_bytes_; }
  bool writable() const { return writable_; }
  /// Files rejected by get() in this process (full paths).
  const std::set<std::string>& rejected() const { return rejected_; }

  /// The file `name` is kept in.
  std::filesystem::path path_of(const std::string& name) const;

 private:
  void evict(const std::filesystem::path& keep);
  void warn(const std::string& message);

  std::filesystem::path dir_;
  uint64_t max_bytes_ = 0;
  std::function<void(const std::string&)> warn_;
  bool writable_ = true;
  std::set<std::string> rejected_;
};

/// 64-bit FNV-1a over the bytes, eight at a time (the tail byte by byte): the
/// cache files' checksum.
uint64_t checksum64(std::span<const std::byte> data);

}  // namespace skyglass::io
