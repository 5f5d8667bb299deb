// stb_image and stb_image_write are compiled into this file with every
// function static (STB_*_STATIC): libtinygltf.so links Debian's libstb.so,
// which exports the same symbol names, and private copies cannot clash with
// it or with anyone else's.
#include "engine/io/png.hpp"

#include "engine/io/atomic_write.hpp"
#include "engine/io/io_error.hpp"

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_HDR  // not needed; keeps the private copy small
#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <limits>
#include <string>
#include <system_error>

namespace skyglass::io {

void write_png(const std::filesystem::path& path, uint32_t width, uint32_t height,
               std::span<const uint8_t> rgba8) {
  // stb_image_write takes the row stride as an int.
  constexpr uint32_t k_max_side = std::numeric_limits<int>::max() / 4;
  if (width == 0 || height == 0 || width > k_max_side || height > k_max_side)
    throw IoError("cannot write " + path.string() + ": invalid image size " + std::to_string(width) + "x" +
                  std::to_string(height));
  if (rgba8.size() != uint64_t{width} * height * 4)
    throw IoError("cannot write " + path.string() + ": got " + std::to_string(rgba8.size()) + " bytes for " +
                  std::to_string(width) + "x" + std::to_string(height) + " RGBA8 pixels");
  write_file_atomic(path, [&](const std::filesystem::path& tmp) {
    errno = 0;
    const int ok = stbi_write_png(tmp.c_str(), static_cast<int>(width), static_cast<int>(height), 4, rgba8.data(),
                                  static_cast<int>(width * 4));
    if (!ok)
      throw IoError("cannot write " + path.string() + ": " +
                    (errno != 0 ? std::error_code(errno, std::generic_category()).message() : "PNG encoding failed"));
  });
}

std::vector<uint8_t> read_png(const std::filesystem::path& path, uint32_t& width, uint32_t& height) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) throw IoError("cannot read " + path.string() + ": " + stbi_failure_reason());
  const auto bytes = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4;
  std::vector<uint8_t> out(data, data + bytes);
  stbi_image_free(data);
  width = static_cast<uint32_t>(w);
  height = static_cast<uint32_t>(h);
  return out;
}

}  // namespace skyglass::io
