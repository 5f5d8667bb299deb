// glTF materials -> Scene::materials, with the spec's defaults for anything
// the file leaves out.
#include "engine/scene/gltf_context.hpp"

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

// KHR_texture_transform is not supported: its texCoord override is honoured,
// a real transform is reported because the texture will be misplaced.
void check_texture_transform(const Context& ctx, const tinygltf::ExtensionMap& ext, TextureRef& ref,
                             const std::string& who) {
  const auto it = ext.find("KHR_texture_transform");
  if (it == ext.end() || !it->second.IsObject()) return;
  const tinygltf::Value& t = it->second;
  if (t.Has("texCoord")) ref.texcoord = static_cast<uint32_t>(std::max(0.0, number(t.Get("texCoord"), 0)));
  bool identity = !t.Has("rotation") || number(t.Get("rotation"), 0) == 0.0;
  for (const char* key : {"offset", "scale"}) {
    if (!t.Has(key)) continue;
    const tinygltf::Value& a = t.Get(key);
    const double neutral = key[0] == 'o' ? 0.0 : 1.0;
    for (int i = 0; i < static_cast<int>(a.ArrayLen()); ++i)
      if (number(a.Get(i), neutral) != neutral) identity = false;
  }
  if (!identity)
    ctx.warn(who + " uses KHR_texture_transform, which is not supported yet; the texture is drawn "
                   "untransformed");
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
  check_texture_transform(ctx, info.extensions, ref, who);
  if (ref.texcoord != 0)
    ctx.warn(who + " reads TEXCOORD_" + std::to_string(ref.texcoord) +
             "; only TEXCOORD_0 is loaded, so it samples with TEXCOORD_0");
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
  return mat;
}

}  // namespace

void convert_materials(const Context& ctx, Scene& out) {
  out.materials.reserve(ctx.model.materials.size() + 1);
  for (std::size_t i = 0; i < ctx.model.materials.size(); ++i)
    out.materials.push_back(convert(ctx, ctx.model.materials[i], i));
}

}  // namespace skyglass::scene::gltf
