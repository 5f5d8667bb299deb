// glTF materials -> Scene::materials, with the spec's defaults for anything
// the file leaves out.
#include "engine/scene/gltf_context.hpp"

#include <algorithm>
#include <cmath>

namespace skyglass::scene::gltf {
namespace {

float finite_or(double v, float fallback) {
  const auto f = static_cast<float>(v);
  return std::isfinite(f) ? f : fallback;
}

double number(const tinygltf::Value& v, double fallback) {
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

glm::vec2 vec2_or(const tinygltf::Value& v, glm::vec2 fallback) {
  if (!v.IsArray() || v.ArrayLen() != 2) return fallback;
  return {finite_or(number(v.Get(0), fallback.x), fallback.x), finite_or(number(v.Get(1), fallback.y), fallback.y)};
}

// KHR_texture_transform: offset, rotation, scale and an optional texCoord
// override, applied per texture slot in the G-buffer shader.
void texture_transform(const tinygltf::ExtensionMap& ext, TextureRef& ref) {
  const auto it = ext.find("KHR_texture_transform");
  if (it == ext.end() || !it->second.IsObject()) return;
  const tinygltf::Value& t = it->second;
  if (t.Has("texCoord")) ref.texcoord = static_cast<uint32_t>(std::clamp(number(t.Get("texCoord"), 0), 0.0, 1e6));
  if (t.Has("offset")) ref.offset = vec2_or(t.Get("offset"), glm::vec2(0.0f));
  if (t.Has("scale")) ref.scale = vec2_or(t.Get("scale"), glm::vec2(1.0f));
  if (t.Has("rotation")) ref.rotation = finite_or(number(t.Get("rotation"), 0), 0.0f);
}

template <class Info>
TextureRef texture(const Context& ctx, const Info& info, const std::string& who) {
  TextureRef ref;
  if (info.index < 0) return ref;
  const auto& m = ctx.model;
  ctx.check_index(info.index, m.textures.size(), "texture", who);
  const auto& tex = m.textures[static_cast<std::size_t>(info.index)];
  if (tex.source < 0) {
    // Only extensions (KTX2, WebP...) give a texture without a source; the
    // file must then list them as required, so this is an optional fallback.
    ctx.warn(who + " uses texture " + std::to_string(info.index) +
             " without a PNG/JPEG source; the slot is left empty");
    return ref;
  }
  ctx.check_index(tex.source, m.images.size(), "image", who);
  if (tex.sampler >= 0) ctx.check_index(tex.sampler, m.samplers.size(), "sampler", who);
  ref.image = tex.source;
  ref.sampler = tex.sampler;
  ref.texcoord = info.texCoord < 0 ? 0 : static_cast<uint32_t>(info.texCoord);
  texture_transform(info.extensions, ref);
  if (ref.texcoord > 1) {
    ctx.warn(who + " reads TEXCOORD_" + std::to_string(ref.texcoord) +
             "; only TEXCOORD_0 and TEXCOORD_1 are loaded, so it samples with TEXCOORD_0");
    ref.texcoord = 0;
  }
  return ref;
}

Material convert(const Context& ctx, const tinygltf::Material& src, std::size_t index) {
  Material mat;
  mat.name = src.name.empty() ? "material " + std::to_string(index) : src.name;
  const std::string who = "material '" + mat.name + "'";
  const auto& pbr = src.pbrMetallicRoughness;

  if (pbr.baseColorFactor.size() == 4)
    for (int i = 0; i < 4; ++i)
      mat.base_color_factor[i] = finite_or(pbr.baseColorFactor[static_cast<std::size_t>(i)], 1.0f);
  mat.base_color_texture = texture(ctx, pbr.baseColorTexture, who + " baseColorTexture");
  mat.metallic_factor = finite_or(pbr.metallicFactor, 1.0f);
  mat.roughness_factor = finite_or(pbr.roughnessFactor, 1.0f);
  mat.metallic_roughness_texture = texture(ctx, pbr.metallicRoughnessTexture, who + " metallicRoughnessTexture");

  if (src.emissiveFactor.size() == 3)
    for (int i = 0; i < 3; ++i)
      mat.emissive_factor[i] = finite_or(src.emissiveFactor[static_cast<std::size_t>(i)], 0.0f);
  mat.emissive_texture = texture(ctx, src.emissiveTexture, who + " emissiveTexture");
  if (const auto it = src.extensions.find("KHR_materials_emissive_strength");
      it != src.extensions.end() && it->second.IsObject() && it->second.Has("emissiveStrength"))
    mat.emissive_strength = std::max(0.0f, finite_or(number(it->second.Get("emissiveStrength"), 1), 1.0f));

  mat.normal_texture = texture(ctx, src.normalTexture, who + " normalTexture");
  mat.normal_scale = finite_or(src.normalTexture.scale, 1.0f);
  mat.occlusion_texture = texture(ctx, src.occlusionTexture, who + " occlusionTexture");
  mat.occlusion_strength = finite_or(src.occlusionTexture.strength, 1.0f);

  if (src.alphaMode.empty() || src.alphaMode == "OPAQUE") {
    mat.alpha_mode = AlphaMode::Opaque;
  } else if (src.alphaMode == "MASK") {
    mat.alpha_mode = AlphaMode::Mask;
  } else if (src.alphaMode == "BLEND") {
    mat.alpha_mode = AlphaMode::Blend;
  } else {
    ctx.warn(who + " has unknown alphaMode '" + src.alphaMode + "'; drawn as OPAQUE");
  }
  mat.alpha_cutoff = finite_or(src.alphaCutoff, 0.5f);
  mat.double_sided = src.doubleSided;
  mat.unlit = src.extensions.count("KHR_materials_unlit") != 0;

  if (const auto it = src.extensions.find("KHR_materials_transmission");
      it != src.extensions.end() && it->second.IsObject()) {
    const tinygltf::Value& t = it->second;
    // Get() returns a null value for a missing key, so the default 0 applies.
    mat.transmission = std::clamp(finite_or(number(t.Get("transmissionFactor"), 0), 0.0f), 0.0f, 1.0f);
    if (t.Has("transmissionTexture"))
      ctx.warn(who + " has a transmissionTexture; only transmissionFactor is used (thin-surface approximation)");
  }
  if (mat.transmission > 0.0f) {
    // Thin transparent surface: no refraction; what is behind shows through
    // with weight `transmission`. See Material::transmission.
    mat.mask_cutoff_in_blend = mat.alpha_mode == AlphaMode::Mask;
    if (mat.alpha_mode == AlphaMode::Opaque) mat.base_color_factor.a = 1.0f;  // OPAQUE ignores alpha
    mat.base_color_factor.a *= 1.0f - mat.transmission;
    mat.alpha_mode = AlphaMode::Blend;
  }
  return mat;
}

}  // namespace

void convert_materials(const Context& ctx, Scene& out) {
  out.materials.reserve(ctx.model.materials.size() + 1);
  for (std::size_t i = 0; i < ctx.model.materials.size(); ++i)
    out.materials.push_back(convert(ctx, ctx.model.materials[i], i));
}

}  // namespace skyglass::scene::gltf
