// The glTF node hierarchy -> world-space draws and cameras. Walks the chosen
// scene depth first, composing parent * local transforms; a node reached
// twice on one path (a cycle) is an error rather than a stack overflow.
#include "engine/scene/gltf_accessor.hpp"

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <limits>

namespace skyglass::scene::gltf {
namespace {

// Deep enough for any real file, shallow enough to stay far from the stack limit.
constexpr int k_max_depth = 1024;
// A node may be the child of several parents, so a small file can describe
// 2^n instances; cap the walk instead of hanging.
constexpr std::size_t k_max_instances = std::size_t{1} << 20;

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

glm::mat4 local_transform(const Context& ctx, const tinygltf::Node& node, const std::string& who) {
  if (!all_finite(node.matrix) || !all_finite(node.translation) || !all_finite(node.rotation) ||
      !all_finite(node.scale))
    ctx.fail(who + " has a non-finite transform value: the file is corrupt; re-export it");
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) ctx.fail(who + " has a matrix of " + std::to_string(node.matrix.size()) + " numbers, not 16");
    glm::mat4 m;
    for (int i = 0; i < 16; ++i)  // both glTF and glm are column-major
      glm::value_ptr(m)[i] = static_cast<float>(node.matrix[static_cast<std::size_t>(i)]);
    return m;
  }
  glm::vec3 t{0.0f}, s{1.0f};
  glm::quat r{1.0f, 0.0f, 0.0f, 0.0f};
  if (!node.translation.empty()) {
    if (node.translation.size() != 3) ctx.fail(who + " translation must have 3 numbers");
    t = glm::vec3(glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4) ctx.fail(who + " rotation must have 4 numbers (x, y, z, w)");
    // glTF stores x, y, z, w; glm::quat's constructor takes w first.
    r = glm::quat(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                  static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
    const float len = glm::length(r);
    if (!(len > 1e-6f)) {
      ctx.warn(who + " has a zero rotation quaternion; using identity");
      r = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    } else {
      r /= len;
    }
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3) ctx.fail(who + " scale must have 3 numbers");
    s = glm::vec3(glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  }
  return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(r) * glm::scale(glm::mat4(1.0f), s);
}

Camera convert_camera(const Context& ctx, const tinygltf::Camera& src, int index, const glm::mat4& world) {
  Camera cam;
  cam.name = src.name.empty() ? "camera " + std::to_string(index) : src.name;
  cam.world = world;
  if (src.type == "orthographic") {
    const auto& o = src.orthographic;
    cam.orthographic = true;
    cam.xmag = static_cast<float>(o.xmag);
    cam.ymag = static_cast<float>(o.ymag);
    cam.znear = static_cast<float>(o.znear);
    cam.zfar = static_cast<float>(o.zfar);
    if (!(cam.zfar > cam.znear)) ctx.warn("camera '" + cam.name + "' is orthographic with zfar <= znear");
  } else {
    if (src.type != "perspective")
      ctx.warn("camera '" + cam.name + "' has unknown type '" + src.type + "'; read as perspective");
    const auto& p = src.perspective;
    cam.yfov = static_cast<float>(p.yfov);
    cam.aspect = static_cast<float>(p.aspectRatio);
    cam.znear = static_cast<float>(p.znear);
    cam.zfar = static_cast<float>(p.zfar);
  }
  return cam;
}

// EXT_mesh_gpu_instancing: per-instance TRS from accessors, each attribute
// optional. Returns an empty list when the node does not use it.
std::vector<glm::mat4> gpu_instances(const Context& ctx, const tinygltf::Node& node, const std::string& who) {
  const auto it = node.extensions.find("EXT_mesh_gpu_instancing");
  if (it == node.extensions.end() || !it->second.IsObject()) return {};
  const tinygltf::Value& attributes = it->second.Get("attributes");
  if (!attributes.IsObject()) ctx.fail(who + " EXT_mesh_gpu_instancing has no 'attributes' object");
  const std::string ext = who + " EXT_mesh_gpu_instancing ";
  std::size_t count = 0;
  bool any = false;
  AccessorData t, r, s;
  auto read = [&](const char* name, int components, AccessorData& data) {
    const tinygltf::Value& v = attributes.Get(name);
    if (v.Type() == tinygltf::NULL_TYPE) return;
    if (!v.IsNumber()) ctx.fail(ext + name + " must be an accessor index");
    // tinygltf's GetNumberAsInt converts a real without a range check (undefined
    // for 4e111, found by the fuzzer): read it as a double and check it first.
    const double index = v.GetNumberAsDouble();
    if (!(index >= 0.0 && index <= double(std::numeric_limits<int>::max())) || index != std::floor(index))
      ctx.fail(ext + name + " must be an accessor index, got " + std::to_string(index));
    data = read_accessor(ctx, static_cast<int>(index), components, ext + name);
    if (any && data.count != count)
      ctx.fail(ext + name + " has " + std::to_string(data.count) + " elements, the other attributes " +
               std::to_string(count));
    count = data.count;
    any = true;
    for (double x : data.values)
      if (!std::isfinite(x)) ctx.fail(ext + name + " has a non-finite value: the file is corrupt; re-export it");
  };
  read("TRANSLATION", 3, t);
  read("ROTATION", 4, r);
  read("SCALE", 3, s);
  if (!any) ctx.fail(ext + "has none of TRANSLATION, ROTATION, SCALE");
  if (count > k_max_instances)
    ctx.fail(ext + "has " + std::to_string(count) + " instances; at most " + std::to_string(k_max_instances) +
             " are supported");
  std::vector<glm::mat4> out(count, glm::mat4(1.0f));
  for (std::size_t i = 0; i < count; ++i) {
    glm::mat4 m(1.0f);
    if (t.count) m = glm::translate(m, glm::vec3(glm::dvec3(t.values[3 * i], t.values[3 * i + 1], t.values[3 * i + 2])));
    if (r.count) {
      glm::quat q(static_cast<float>(r.values[4 * i + 3]), static_cast<float>(r.values[4 * i]),
                  static_cast<float>(r.values[4 * i + 1]), static_cast<float>(r.values[4 * i + 2]));
      const float len = glm::length(q);
      m = m * glm::mat4_cast(len > 1e-6f ? q / len : glm::quat(1, 0, 0, 0));
    }
    if (s.count) m = glm::scale(m, glm::vec3(glm::dvec3(s.values[3 * i], s.values[3 * i + 1], s.values[3 * i + 2])));
    out[i] = m;
  }
  return out;
}

struct Walker {
  const Context& ctx;
  Scene& out;
  std::vector<bool> on_path;
  bool warned_skin = false;
  std::size_t instances = 0;

  void visit(int index, const glm::mat4& parent, int depth, const std::string& parent_name) {
    const auto& m = ctx.model;
    ctx.check_index(index, m.nodes.size(), "node", parent_name);
    const auto ui = static_cast<std::size_t>(index);
    const auto& node = m.nodes[ui];
    const std::string who = "node " + std::to_string(index) + (node.name.empty() ? "" : " '" + node.name + "'");
    if (on_path[ui]) ctx.fail(who + " is its own ancestor: the node hierarchy has a cycle");
    if (depth > k_max_depth) ctx.fail(who + " is nested more than " + std::to_string(k_max_depth) + " levels deep");
    if (++instances > k_max_instances)
      ctx.fail("the node hierarchy expands to more than " + std::to_string(k_max_instances) +
               " node instances (nodes shared by many parents); flatten it");
    on_path[ui] = true;

    const glm::mat4 world = parent * local_transform(ctx, node, who);
    if (node.mesh >= 0) {
      ctx.check_index(node.mesh, out.meshes.size(), "mesh", who);
      if (node.skin >= 0 && !warned_skin) {
        ctx.warn(who + " is skinned; skinning is not supported, so it is drawn in its bind pose");
        warned_skin = true;
      }
      // Instanced nodes draw once per instance (node world * instance TRS), never the node itself.
      std::vector<glm::mat4> placements = gpu_instances(ctx, node, who);
      if (placements.empty()) placements.push_back(glm::mat4(1.0f));
      instances += placements.size() - 1;
      if (instances > k_max_instances)
        ctx.fail("the scene expands to more than " + std::to_string(k_max_instances) +
                 " node instances (EXT_mesh_gpu_instancing instances included); split the scene");
      for (const glm::mat4& local : placements) {
        const glm::mat4 placed = world * local;
        const bool flips = glm::determinant(glm::mat3(placed)) < 0.0f;
        for (uint32_t p : out.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
          out.draws.push_back(Draw{p, placed, flips});
          out.bounds.extend(out.primitives[p].bounds.transformed(placed));
        }
      }
    }
    if (node.camera >= 0) {
      ctx.check_index(node.camera, m.cameras.size(), "camera", who);
      out.cameras.push_back(convert_camera(ctx, m.cameras[static_cast<std::size_t>(node.camera)], node.camera, world));
    }
    for (int child : node.children) visit(child, world, depth + 1, who);
    on_path[ui] = false;
  }
};

}  // namespace

void convert_nodes(const Context& ctx, Scene& out) {
  const auto& m = ctx.model;
  // Roots: the default scene, else scene 0, else every node nobody parents.
  std::vector<int> roots;
  if (m.defaultScene >= 0) {
    ctx.check_index(m.defaultScene, m.scenes.size(), "scene", "the default scene ('scene')");
    roots = m.scenes[static_cast<std::size_t>(m.defaultScene)].nodes;
  } else if (!m.scenes.empty()) {
    roots = m.scenes.front().nodes;
  } else {
    std::vector<bool> is_child(m.nodes.size(), false);
    for (const auto& n : m.nodes)
      for (int c : n.children)
        if (c >= 0 && static_cast<std::size_t>(c) < m.nodes.size()) is_child[static_cast<std::size_t>(c)] = true;
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
      if (!is_child[i]) roots.push_back(static_cast<int>(i));
  }

  Walker walker{ctx, out, std::vector<bool>(m.nodes.size(), false)};
  for (int root : roots) walker.visit(root, glm::mat4(1.0f), 0, "the scene's node list");
}

}  // namespace skyglass::scene::gltf
