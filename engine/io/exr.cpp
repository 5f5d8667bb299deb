#include "engine/io/exr.hpp"

#include "engine/io/atomic_write.hpp"
#include "engine/io/io_error.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>

#include <exception>
#include <limits>
#include <string>

namespace skyglass::io {
namespace {

// OpenEXR addresses pixels with int; keep every byte offset representable.
constexpr uint64_t k_max_pixels = std::numeric_limits<int>::max() / 16;

}  // namespace

void write_exr(const std::filesystem::path& path, uint32_t width, uint32_t height,
               std::span<const float> rgba, std::span<const float> z,
               const std::map<std::string, std::string>& attributes) {
  const uint64_t pixels = uint64_t{width} * height;
  if (width == 0 || height == 0 || pixels > k_max_pixels)
    throw IoError("cannot write " + path.string() + ": invalid image size " + std::to_string(width) + "x" +
                  std::to_string(height));
  if (rgba.size() != pixels * 4)
    throw IoError("cannot write " + path.string() + ": got " + std::to_string(rgba.size()) +
                  " RGBA floats for " + std::to_string(width) + "x" + std::to_string(height) + " pixels");
  if (!z.empty() && z.size() != pixels)
    throw IoError("cannot write " + path.string() + ": got " + std::to_string(z.size()) +
                  " depth values for " + std::to_string(pixels) + " pixels");

  write_file_atomic(path, [&](const std::filesystem::path& tmp) {
    try {
      Imf::Header header(static_cast<int>(width), static_cast<int>(height));
      header.compression() = Imf::ZIP_COMPRESSION;
      for (const auto& [name, value] : attributes) header.insert(name, Imf::StringAttribute(value));
      // OpenEXR's FrameBuffer takes char*, but OutputFile only reads from it.
      char* base = const_cast<char*>(reinterpret_cast<const char*>(rgba.data()));
      const std::size_t px = 4 * sizeof(float), row = px * width;
      Imf::FrameBuffer fb;
      const char* names[4] = {"R", "G", "B", "A"};
      for (int c = 0; c < 4; ++c) {
        header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
        fb.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), px, row));
      }
      if (!z.empty()) {
        header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
        fb.insert("Z", Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(z.data())),
                                  sizeof(float), sizeof(float) * width));
      }
      Imf::OutputFile file(tmp.c_str(), header);
      file.setFrameBuffer(fb);
      file.writePixels(static_cast<int>(height));
    } catch (const IoError&) {
      throw;
    } catch (const std::exception& e) {
      throw IoError("cannot write " + path.string() + ": " + e.what());
    }
  });
}

ExrImage read_exr(const std::filesystem::path& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const int64_t w = int64_t{dw.max.x} - dw.min.x + 1, h = int64_t{dw.max.y} - dw.min.y + 1;
    if (w <= 0 || h <= 0 || uint64_t(w) * uint64_t(h) > k_max_pixels)
      throw IoError("cannot read " + path.string() + ": invalid data window");
    ExrImage img;
    img.width = static_cast<uint32_t>(w);
    img.height = static_cast<uint32_t>(h);
    const auto pixels = static_cast<std::size_t>(w * h);
    img.rgba.assign(pixels * 4, 0.0f);
    const bool has_z = file.header().channels().findChannel("Z") != nullptr;
    if (has_z) img.z.assign(pixels, 0.0f);

    // Slice::Make handles data windows that do not start at (0, 0).
    Imf::FrameBuffer fb;
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c)
      fb.insert(names[c], Imf::Slice::Make(Imf::FLOAT, img.rgba.data() + c, dw, 4 * sizeof(float), 0, 1, 1,
                                           c == 3 ? 1.0 : 0.0));
    if (has_z) fb.insert("Z", Imf::Slice::Make(Imf::FLOAT, img.z.data(), dw, sizeof(float)));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return img;
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& e) {
    throw IoError("cannot read " + path.string() + ": " + e.what());
  }
}

std::map<std::string, std::string> read_exr_attributes(const std::filesystem::path& path) {
  try {
    Imf::InputFile file(path.c_str());
    std::map<std::string, std::string> out;
    for (auto it = file.header().begin(); it != file.header().end(); ++it)
      if (const auto* a = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) out[it.name()] = a->value();
    return out;
  } catch (const std::exception& e) {
    throw IoError("cannot read " + path.string() + ": " + e.what());
  }
}

}  // namespace skyglass::io
