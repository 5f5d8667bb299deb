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
