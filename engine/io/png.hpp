// PNG output of 8-bit previews (tone-mapped frames, debug views) and input
// for tests.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace skyglass::io {

/// Writes an RGBA8 PNG (rows top to bottom) atomically. Throws IoError naming
/// the file on a size mismatch or a write failure.
void write_png(const std::filesystem::path& path, uint32_t width, uint32_t height,
               std::span<const uint8_t> rgba8);

/// Reads any PNG (or other format stb_image knows) as RGBA8. Throws IoError
/// naming the file and stb_image's reason.
std::vector<uint8_t> read_png(const std::filesystem::path& path, uint32_t& width, uint32_t& height);

}  // namespace skyglass::io
