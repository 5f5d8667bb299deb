// OpenEXR output of rendered frames: linear HDR colour plus depth, stored as
// 32-bit floats so the values a test compares are the values the renderer
// produced (no half-float rounding of radiance or of metres).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <span>
#include <vector>

namespace skyglass::io {

/// Writes a scanline EXR (ZIP compression) with FLOAT channels R, G, B, A
/// and, when `z` is not empty, Z. `rgba` is width*height*4 linear values, rows
/// top to bottom; `z` is width*height view-space distances in metres (or
/// empty). Written atomically (write_file_atomic). Throws IoError naming the
/// file on a size mismatch or any write failure. `attributes` become string
/// attributes of the header (e.g. "radianceUnits"), so a reader knows what the
/// numbers mean.
void write_exr(const std::filesystem::path& path, uint32_t width, uint32_t height,
               std::span<const float> rgba, std::span<const float> z,
               const std::map<std::string, std::string>& attributes = {});

/// The string attributes of an EXR header (all of them, by name).
std::map<std::string, std::string> read_exr_attributes(const std::filesystem::path& path);

/// A decoded EXR: rgba has width*height*4 floats (A = 1 where the file has
/// none), z has width*height floats or is empty when the file has no Z.
struct ExrImage {
  uint32_t width = 0, height = 0;
  std::vector<float> rgba;
  std::vector<float> z;
};

/// Reads an EXR's R, G, B, A and Z channels (any pixel type, converted to
/// float). Throws IoError naming the file when it is missing or not an EXR.
ExrImage read_exr(const std::filesystem::path& path);

}  // namespace skyglass::io
