// The CPU-side scene: everything the renderer uploads, flattened out of a
// glTF file into plain arrays. No GPU types here, so the loader and its
// tests run without a device.
//
// Layout: Scene::vertices and Scene::indices hold every primitive back to back.
// A primitive's indices are local to its own vertex range, so a draw is
//   vkCmdDrawIndexed(index_count, 1, first_index, vertex_offset, 0).
#pragma once

#include "engine/scene/aabb.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/view.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace skyglass::scene {

/// One vertex as the vertex shader reads it (binding 0, 72-byte stride).
struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec2 uv{0.0f};   ///< TEXCOORD_0
  glm::vec2 uv1{0.0f};  ///< TEXCOORD_1 (zeros when the primitive has none)
  /// glTF TANGENT: xyz unit tangent, w = +-1 bitangent sign
  /// (bitangent = cross(normal, tangent.xyz) * w). Generated from the normal
  /// map's UV set when the file has none (see gltf_tangents.cpp).
  glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};
  /// glTF COLOR_0 (linear RGBA; VEC3 files get alpha 1): multiplies the base colour.
  glm::vec4 color{1.0f};
};
static_assert(sizeof(Vertex) == 72, "Vertex must stay tightly packed: it is uploaded as is");

struct Primitive {
  uint32_t first_index = 0;    ///< into Scene::indices
  uint32_t index_count = 0;    ///< a multiple of 3 (triangle list)
  int32_t vertex_offset = 0;   ///< into Scene::vertices; indices are relative to it
  uint32_t vertex_count = 0;
  uint32_t material = 0;       ///< into Scene::materials, always valid
  Aabb bounds;                 ///< object space
};

struct Mesh {
  std::string name;
  std::vector<uint32_t> primitives;  ///< into Scene::primitives
};

enum class AlphaMode { Opaque, Mask, Blend };

/// A texture slot of a material. image/sampler index Scene::images and
/// Scene::samplers; -1 = no texture (sampler -1 = the default sampler).
struct TextureRef {
  int32_t image = -1;
  int32_t sampler = -1;
  uint32_t texcoord = 0;  ///< TEXCOORD_n set: 0 or 1 (others fall back to 0 with a warning)
  /// KHR_texture_transform (identity without it): uv' = T(offset) R(rotation) S(scale) uv.
  glm::vec2 offset{0.0f};
  float rotation = 0.0f;  ///< radians, counter-clockwise in UV space as the extension defines
  glm::vec2 scale{1.0f};
  bool valid() const { return image >= 0; }
  /// The two rows of the 2x3 affine UV transform the extension defines.
  void transform_rows(glm::vec3& row0, glm::vec3& row1) const;
};

/// glTF metallic-roughness material with the spec's defaults.
struct Material {
  std::string name;
  glm::vec4 base_color_factor{1.0f};  ///< linear
  TextureRef base_color_texture;      ///< sRGB
  float metallic_factor = 1.0f;
  float roughness_factor = 1.0f;
  TextureRef metallic_roughness_texture;  ///< linear; G = roughness, B = metallic
  glm::vec3 emissive_factor{0.0f};        ///< linear
  /// KHR_materials_emissive_strength (1 without it). The renderer multiplies
  /// emissive_factor by it; it is kept apart so the file's values stay visible.
  float emissive_strength = 1.0f;
  TextureRef emissive_texture;  ///< sRGB
  TextureRef normal_texture;    ///< linear, tangent space
  float normal_scale = 1.0f;
  TextureRef occlusion_texture;  ///< linear, R channel
  float occlusion_strength = 1.0f;
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;  ///< only for AlphaMode::Mask
  bool double_sided = false;
  /// KHR_materials_unlit: the base colour is the output radiance, no lighting.
  bool unlit = false;
  /// KHR_materials_transmission factor (0 without it). Approximated as a thin
  /// transparent surface: a material with transmission > 0 is turned into
  /// AlphaMode::Blend with base_color_factor.a *= 1 - transmission (no
  /// refraction, no tinting of what is behind). A MASK material keeps its
  /// alpha_cutoff, which the transparency pass should still apply (mask_cutoff_in_blend).
  float transmission = 0.0f;
  /// True when a MASK material became BLEND through transmission: fragments
  /// with alpha below alpha_cutoff are holes.
  bool mask_cutoff_in_blend = false;
};

/// A decoded image, always RGBA8 (1/2/3-channel and 16-bit sources are
/// expanded / rounded on load). Whether it is sRGB depends on the material slot
/// that samples it, so the renderer decides the Vulkan format.
struct ImageData {
  std::string name;
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba8;  ///< width * height * 4 bytes, rows top to bottom
};

enum class Filter { Nearest, Linear };
enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };

/// glTF sampler. Filters the file leaves out default to linear with mipmaps.
struct SamplerDesc {
  Filter mag = Filter::Linear, min = Filter::Linear;
  bool mipmaps = true;  ///< false for glTF minFilter NEAREST / LINEAR
  Filter mip = Filter::Linear;
  Wrap wrap_u = Wrap::Repeat, wrap_v = Wrap::Repeat;
};

/// One primitive placed in the world by a node (or by one instance of
/// EXT_mesh_gpu_instancing, which the loader expands into one Draw each).
struct Draw {
  uint32_t primitive = 0;  ///< into Scene::primitives
  glm::mat4 world{1.0f};   ///< object -> world
  /// det(world) < 0: mirrored, so front faces wind the other way; swap the
  /// pipeline's frontFace (or cull mode) for this draw.
  bool flips_winding = false;
};

struct Scene {
  std::string source;  ///< the file it was loaded from
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<Primitive> primitives;
  std::vector<Mesh> meshes;  ///< same order as the glTF meshes
  /// Always >= 1: a default material (spec defaults, named "default") is
  /// appended when some primitive has none.
  std::vector<Material> materials;
  std::vector<ImageData> images;
  /// Same order as the glTF samplers; a TextureRef with sampler -1 uses SamplerDesc{}.
  std::vector<SamplerDesc> samplers;
  std::vector<Draw> draws;
  std::vector<Camera> cameras;  ///< one per camera node, world transform applied
  Aabb bounds;                  ///< world space, over all draws
  /// Things that were loaded with a loss (skipped primitives, ignored
  /// extensions...). Each names the object; show them to the user.
  std::vector<std::string> warnings;

  /// True when `draw`'s material uses AlphaMode::Blend (false for an index
  /// outside the scene's arrays).
  bool is_blend(const Draw& draw) const;
  /// True when some material of a drawn primitive uses AlphaMode::Blend, i.e.
  /// the frame needs a transparency pass.
  bool has_blend_materials() const;
};

/// A scene file the loader refuses. what() names the file, what is wrong, and
/// what to do about it.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// glTF extensions a file may list in extensionsRequired. Anything else there
/// makes load_gltf() refuse the file (naming the extension); extensions that
/// are only "used" are ignored with a warning where that loses information.
const std::vector<std::string>& supported_required_extensions();

/// Extensions the loader reads (the required-capable ones above plus
/// KHR_materials_transmission, which is approximated); used-only extensions
/// outside this list are reported as ignored.
const std::vector<std::string>& handled_extensions();

/// Loads a .gltf (with external or embedded buffers and images) or a .glb.
/// Builds the default scene (else scene 0, else every root node). Validates
/// every index, accessor and buffer range, so malformed files throw SceneError
/// instead of reading out of bounds. Throws SceneError when the file is
/// missing, unreadable, not glTF, truncated, requires an unsupported
/// extension, or has nothing to draw.
Scene load_gltf(const std::filesystem::path& path);

/// load_gltf() on bytes already in memory (the fuzz targets use it). `name`
/// stands for the file in messages and its extension says whether a GLB is
/// expected; external buffers and images are resolved relative to `base_dir`.
Scene load_gltf_from_memory(std::string_view bytes, const std::string& name,
                            const std::filesystem::path& base_dir);

}  // namespace skyglass::scene
