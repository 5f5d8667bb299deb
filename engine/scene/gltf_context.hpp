// Private to skyglass_scene: state shared by the glTF conversion steps
// (gltf_*.cpp). Each step validates what it reads and reports problems
// through Context, so every message names the file.
#pragma once

#include "engine/scene/scene.hpp"
#include "engine/scene/tangents.hpp"

#include <tiny_gltf.h>

#include <cstddef>
#include <string>

namespace skyglass::scene::gltf {

struct Context {
  const tinygltf::Model& model;
  std::string file;  // for messages
  std::vector<std::string>& warnings;

  /// Throws SceneError "<file>: <what>". `what` should say what is wrong and,
  /// where it helps, what to do.
  [[noreturn]] void fail(const std::string& what) const;
  void warn(const std::string& what) const;

  /// Fails unless 0 <= index < size; `kind` names the array, `user` the referrer.
  void check_index(int index, std::size_t size, const char* kind, const std::string& user) const;
};

/// Images larger than this (per side, or in total) are refused before they
/// are decoded: a few bytes of PNG header can ask stb_image for gigabytes.
constexpr int k_max_image_dimension = 16384;             // Vulkan's common maxImageDimension2D
constexpr int64_t k_max_image_pixels = int64_t{1} << 26;  // 8192 x 8192: 256 MiB as RGBA8

/// tinygltf's image callback (TinyGLTF::SetImageLoader): checks the declared
/// size against the limits above, then decodes with tinygltf's default
/// loader. Throws SceneError naming the image and its size; `user_data` is
/// the file name (a const std::string*).
bool load_image_checked(tinygltf::Image* image, int image_index, std::string* err, std::string* warn,
                        int req_width, int req_height, const unsigned char* bytes, int size, void* user_data);

// --- the conversion steps, in the order load_gltf() runs them ---

/// Scene::images, one per glTF image, decoded to RGBA8.
void convert_images(const Context& ctx, Scene& out);
/// Scene::samplers, one per glTF sampler.
void convert_samplers(const Context& ctx, Scene& out);
/// Scene::materials, one per glTF material (the default one is added later).
void convert_materials(const Context& ctx, Scene& out);
/// Scene::meshes and their primitives, vertices and indices. Primitives
/// without a material get `default_material`, which the caller must create if
/// `needs_default_material` comes back true.
void convert_meshes(const Context& ctx, uint32_t default_material, bool& needs_default_material,
                    Scene& out);
/// Scene::draws, cameras and bounds from the node hierarchy of the chosen scene.
void convert_nodes(const Context& ctx, Scene& out);

}  // namespace skyglass::scene::gltf
