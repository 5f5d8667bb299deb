// glTF images and samplers -> Scene::images (decoded RGBA8) and
// Scene::samplers. tinygltf decodes PNG/JPEG with stb_image; this converts
// whatever channel count and bit depth came out to the one format the
// renderer uploads.
#include "engine/scene/gltf_context.hpp"

#include <stb_image.h>

#include <cstring>

namespace skyglass::scene::gltf {
namespace {

ImageData convert_image(const Context& ctx, const tinygltf::Image& src, std::size_t index) {
  ImageData img;
  img.name = !src.name.empty() ? src.name : !src.uri.empty() && src.uri.rfind("data:", 0) != 0
                                                ? src.uri
                                                : "image " + std::to_string(index);
  const std::string who = "image '" + img.name + "'";
  if (src.image.empty() || src.width <= 0 || src.height <= 0)
    ctx.fail(who + " was not decoded (only PNG and JPEG are supported); convert it to PNG");
  const int channels = src.component;
  const int bytes = src.bits / 8;
  if (channels < 1 || channels > 4 || (src.bits != 8 && src.bits != 16))
    ctx.fail(who + " has " + std::to_string(channels) + " channels of " + std::to_string(src.bits) +
             " bits; only 1-4 channels of 8 or 16 bits are supported");
  const auto w = static_cast<std::size_t>(src.width), h = static_cast<std::size_t>(src.height);
  const std::size_t pixels = w * h;
  if (src.image.size() != pixels * static_cast<std::size_t>(channels * bytes))
    ctx.fail(who + " has " + std::to_string(src.image.size()) + " bytes of pixels, expected " +
             std::to_string(pixels * static_cast<std::size_t>(channels * bytes)));

  img.width = static_cast<uint32_t>(src.width);
  img.height = static_cast<uint32_t>(src.height);
  img.rgba8.resize(pixels * 4);
  const unsigned char* in = src.image.data();
  // One channel as 8 bits: 16-bit values are rounded, not truncated.
  auto channel = [&](std::size_t pixel, int c) -> uint8_t {
    const std::size_t at = (pixel * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)) *
                           static_cast<std::size_t>(bytes);
    if (bytes == 1) return in[at];
    uint16_t v;
    std::memcpy(&v, in + at, 2);  // stb_image returns native-endian uint16
    return static_cast<uint8_t>((v * 255u + 32767u) / 65535u);
  };
  for (std::size_t p = 0; p < pixels; ++p) {
    uint8_t* o = &img.rgba8[p * 4];
    switch (channels) {
      case 1: o[0] = o[1] = o[2] = channel(p, 0); o[3] = 255; break;  // grey
      case 2: o[0] = o[1] = o[2] = channel(p, 0); o[3] = channel(p, 1); break;  // grey + alpha
      case 3: o[0] = channel(p, 0); o[1] = channel(p, 1); o[2] = channel(p, 2); o[3] = 255; break;
      default: for (int c = 0; c < 4; ++c) o[c] = channel(p, c); break;
    }
  }
  return img;
}

Filter mag_filter(const Context& ctx, int value, const std::string& who) {
  switch (value) {
    case -1:
    case TINYGLTF_TEXTURE_FILTER_LINEAR: return Filter::Linear;
    case TINYGLTF_TEXTURE_FILTER_NEAREST: return Filter::Nearest;
    default:
      ctx.warn(who + " has invalid magFilter " + std::to_string(value) + "; using LINEAR");
      return Filter::Linear;
  }
}

// glTF packs the minification filter and the mip mode into one enum.
void min_filter(const Context& ctx, int value, const std::string& who, SamplerDesc& s) {
  switch (value) {
    case -1: break;  // unspecified: keep trilinear defaults
    case TINYGLTF_TEXTURE_FILTER_NEAREST: s.min = Filter::Nearest; s.mipmaps = false; break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR: s.min = Filter::Linear; s.mipmaps = false; break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: s.min = Filter::Nearest; s.mip = Filter::Nearest; break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: s.min = Filter::Linear; s.mip = Filter::Nearest; break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: s.min = Filter::Nearest; s.mip = Filter::Linear; break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: s.min = Filter::Linear; s.mip = Filter::Linear; break;
    default: ctx.warn(who + " has invalid minFilter " + std::to_string(value) + "; using trilinear"); break;
  }
}

Wrap wrap(const Context& ctx, int value, const std::string& who) {
  switch (value) {
    case TINYGLTF_TEXTURE_WRAP_REPEAT: return Wrap::Repeat;
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return Wrap::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return Wrap::MirroredRepeat;
    default:
      ctx.warn(who + " has invalid wrap mode " + std::to_string(value) + "; using REPEAT");
      return Wrap::Repeat;
  }
}

uint32_t be32(const unsigned char* p) {
  return uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | uint32_t{p[3]};
}

// stb_image trusts a PNG chunk's length and grows its buffer to it before
// reading the data, so 8 bytes claiming a 2 GB IDAT cost 2 GB (found by
// fuzz_gltf). Returns a message for the first chunk that claims more bytes
// than the image has, else "".
std::string png_chunk_overrun(const unsigned char* bytes, std::size_t size) {
  static const unsigned char k_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size < 8 || std::memcmp(bytes, k_signature, 8) != 0) return "";
  for (std::size_t at = 8; size - at >= 12;) {  // length, type, data, CRC
    const std::size_t length = be32(bytes + at);
    if (length > size - at - 12)
      return "its PNG chunk at byte " + std::to_string(at) + " declares " + std::to_string(length) +
             " bytes of data but only " + std::to_string(size - at - 12) + " follow";
    if (std::memcmp(bytes + at + 4, "IEND", 4) == 0) break;
    at += 12 + length;
  }
  return "";
}

}  // namespace

bool load_image_checked(tinygltf::Image* image, int image_index, std::string* err, std::string* warn,
                        int req_width, int req_height, const unsigned char* bytes, int size, void* user_data) {
  const auto& file = *static_cast<const std::string*>(user_data);
  const std::string who =
      file + ": image '" + (!image->name.empty() ? image->name : "image " + std::to_string(image_index)) + "'";
  if (size < 0) throw SceneError(who + " has a negative size");
  if (const std::string overrun = png_chunk_overrun(bytes, static_cast<std::size_t>(size)); !overrun.empty())
    throw SceneError(who + " is a corrupt PNG: " + overrun + "; re-export it");
  int w = 0, h = 0, channels = 0;
  // stbi_info reads only the header; an undecodable image is left to the
  // default loader, which reports it.
  if (stbi_info_from_memory(bytes, size, &w, &h, &channels) != 0 &&
      (w > k_max_image_dimension || h > k_max_image_dimension ||
       int64_t{w} * int64_t{h} > k_max_image_pixels))
    throw SceneError(who + " is " + std::to_string(w) + " x " + std::to_string(h) + " pixels; at most " +
                     std::to_string(k_max_image_dimension) + " per side and " +
                     std::to_string(k_max_image_pixels) + " in total are supported: downscale it");
  return tinygltf::LoadImageData(image, image_index, err, warn, req_width, req_height, bytes, size, nullptr);
}

void convert_images(const Context& ctx, Scene& out) {
  out.images.reserve(ctx.model.images.size());
  for (std::size_t i = 0; i < ctx.model.images.size(); ++i)
    out.images.push_back(convert_image(ctx, ctx.model.images[i], i));
}

void convert_samplers(const Context& ctx, Scene& out) {
  out.samplers.reserve(ctx.model.samplers.size());
  for (std::size_t i = 0; i < ctx.model.samplers.size(); ++i) {
    const auto& src = ctx.model.samplers[i];
    const std::string who = "sampler " + std::to_string(i);
    SamplerDesc s;
    s.mag = mag_filter(ctx, src.magFilter, who);
    min_filter(ctx, src.minFilter, who, s);
    s.wrap_u = wrap(ctx, src.wrapS, who);
    s.wrap_v = wrap(ctx, src.wrapT, who);
    out.samplers.push_back(s);
  }
}

}  // namespace skyglass::scene::gltf
