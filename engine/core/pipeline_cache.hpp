#pragma once
// The on-disk pipeline cache: a file is used only when its header matches this
// device (a stale or foreign file is ignored with a warning, never passed to the
// driver), and saving writes a temporary file then renames it, so a crash mid-write
// never leaves a truncated cache behind.
#include <vulkan/vulkan_core.h>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace skyglass::core {

/// Empty when the data is a valid cache for `device`; else why not.
std::string check_pipeline_cache_header(std::span<const std::byte> data,
                                        const VkPhysicalDeviceProperties& device);

/// The file's bytes if it exists and its header matches; empty otherwise. A mismatch or
/// an unreadable file sets `warning` (a missing file does not).
std::vector<std::byte> load_pipeline_cache_file(const std::string& path,
                                                const VkPhysicalDeviceProperties& device,
                                                std::string& warning);

/// Creates the parent directories, writes `path`.tmp.<pid> and renames it over `path`.
/// Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, std::span<const std::byte> data);

}  // namespace skyglass::core
