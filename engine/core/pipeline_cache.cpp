#include "engine/core/pipeline_cache.hpp"

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace skyglass::core {

std::string check_pipeline_cache_header(std::span<const std::byte> data,
                                        const VkPhysicalDeviceProperties& device) {
  VkPipelineCacheHeaderVersionOne header;
  if (data.size() < sizeof(header)) return "file is shorter than a pipeline cache header";
  std::memcpy(&header, data.data(), sizeof(header));
  if (header.headerSize < sizeof(header) || header.headerSize > data.size())
    return "bad header size";
  if (header.headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE) return "unknown header version";
  if (header.vendorID != device.vendorID || header.deviceID != device.deviceID)
    return "written for another device";
  if (std::memcmp(header.pipelineCacheUUID, device.pipelineCacheUUID, VK_UUID_SIZE) != 0)
    return "written by another driver version";
  return {};
}

std::vector<std::byte> load_pipeline_cache_file(const std::string& path,
                                                const VkPhysicalDeviceProperties& device,
                                                std::string& warning) {
  warning.clear();
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(path, ec)) return {};
  std::ifstream in(path, std::ios::binary);
  std::vector<std::byte> data;
  if (in) {
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if (size > 0) {
      data.resize(static_cast<size_t>(size));
      in.read(reinterpret_cast<char*>(data.data()), size);
    }
  }
  if (!in) {
    warning = "cannot read pipeline cache '" + path + "'; starting with an empty cache";
    return {};
  }
  if (std::string why = check_pipeline_cache_header(data, device); !why.empty()) {
    warning = "ignoring pipeline cache '" + path + "': " + why;
    return {};
  }
  return data;
}

void write_file_atomically(const std::string& path, std::span<const std::byte> data) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec)
    throw std::runtime_error("cannot create directory '" + target.parent_path().string() +
                             "': " + ec.message());
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data.data()),
              static_cast<std::streamsize>(data.size()));
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write '" + tmp + "': disk full or no permission");
    }
  }
  // rename() is atomic on POSIX: readers see the old file or the new one, never half.
  fs::rename(tmp, target, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot replace '" + path + "': " + reason);
  }
}

}  // namespace skyglass::core
