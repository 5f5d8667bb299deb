// file::Description -> SceneFile: loads every referenced glTF once, appends
// its arrays to the composed scene with index offsets, and expands
// instances, prefabs and instance sets into draws. Prefab cycles and counts
// over the limits are refused with the JSON path that caused them.
#include "engine/scene/scene_file_desc.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <fstream>
#include <iterator>

namespace skyglass::scene::file {
namespace {

// splitmix64: tiny, fast and identical on every platform (std:: distributions are not).
struct Random {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  float uniform(float lo, float hi) {  // [lo, hi)
    return lo + (hi - lo) * static_cast<float>(static_cast<double>(next() >> 11) * 0x1.0p-53);
  }
};

// A model's draws in the composed scene, before any instance transform.
struct ModelDraws {
  std::vector<Draw> draws;
};

class Composer {
 public:
  Composer(const Description& d, const std::filesystem::path& base) : d_(d), base_(base) {
    out_.source = d.file;
    out_.scene.source = d.file;
  }

  SceneFile run() {
    for (const Placement& p : d_.instances) place(p, glm::mat4(1.0f), "", p.name);
    for (const InstanceSet& s : d_.sets) expand_set(s);
    out_.views = d_.views;
    out_.sun = d_.sun;
    out_.atmosphere = d_.atmosphere;
    out_.visibility_m = d_.visibility_m;
    out_.exposure_ev100 = d_.exposure_ev100;
    out_.exposure_auto = d_.exposure_auto;
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw SceneError(d_.file + ": " + path + ": " + what);
  }

  // Loads `name` on first use and appends it to the composed scene.
  const ModelDraws& model(const std::string& name, const std::string& path) {
    if (const auto it = loaded_.find(name); it != loaded_.end()) return it->second;
    const auto entry = d_.models.find(name);
    if (entry == d_.models.end()) fail(path + ".model", "no model named '" + name + "' in $.models");
    const std::filesystem::path file = base_ / entry->second;
    Scene src;
    try {
      src = load_gltf(file);
    } catch (const SceneError& e) {
      fail(d_.model_paths.at(name), e.what());
    }
    return loaded_[name] = append(src);
  }

  ModelDraws append(const Scene& src) {
    Scene& dst = out_.scene;
    const auto images = static_cast<int32_t>(dst.images.size()), samplers = static_cast<int32_t>(dst.samplers.size());
    const auto materials = static_cast<uint32_t>(dst.materials.size()), prims = static_cast<uint32_t>(dst.primitives.size());
    const auto vertices = static_cast<int64_t>(dst.vertices.size());
    const auto indices = static_cast<uint64_t>(dst.indices.size());
    if (vertices + static_cast<int64_t>(src.vertices.size()) > INT32_MAX ||
        indices + src.indices.size() > UINT32_MAX)
      fail("$.models", "the models together exceed 2^31 vertices or 2^32 indices");
    dst.vertices.insert(dst.vertices.end(), src.vertices.begin(), src.vertices.end());
    dst.indices.insert(dst.indices.end(), src.indices.begin(), src.indices.end());
    dst.images.insert(dst.images.end(), src.images.begin(), src.images.end());
    dst.samplers.insert(dst.samplers.end(), src.samplers.begin(), src.samplers.end());
    for (Material m : src.materials) {
      for (TextureRef* t : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture,
                            &m.occlusion_texture, &m.emissive_texture}) {
        if (t->image >= 0) t->image += images;
        if (t->sampler >= 0) t->sampler += samplers;
      }
      dst.materials.push_back(std::move(m));
    }
    for (Primitive p : src.primitives) {
      p.first_index += static_cast<uint32_t>(indices);
      p.vertex_offset += static_cast<int32_t>(vertices);
      p.material += materials;
      dst.primitives.push_back(p);
    }
    for (const std::string& w : src.warnings) dst.warnings.push_back(w);
    ModelDraws md;
    for (Draw d : src.draws) {
      d.primitive += prims;
      md.draws.push_back(d);
    }
    return md;
  }

  // The primitive `p` drawn with override `name`: copies of the primitive and
  // its material, made once per (primitive, override).
  uint32_t overridden(uint32_t p, const std::string& name, const std::string& path) {
    const auto key = std::make_pair(p, name);
    if (const auto it = overrides_.find(key); it != overrides_.end()) return it->second;
    const auto o = d_.materials.find(name);
    if (o == d_.materials.end()) fail(path + ".material", "no material named '" + name + "' in $.materials");
    Scene& s = out_.scene;
    Material m = s.materials[s.primitives[p].material];
    const MaterialOverride& v = o->second;
    if (v.base_color) m.base_color_factor = *v.base_color;
    if (v.alpha_mode) m.alpha_mode = *v.alpha_mode;
    if (v.alpha_cutoff) m.alpha_cutoff = *v.alpha_cutoff;
    if (v.metallic) m.metallic_factor = *v.metallic;
    if (v.roughness) m.roughness_factor = *v.roughness;
    if (v.emissive) m.emissive_factor = *v.emissive;
    if (v.double_sided) m.double_sided = *v.double_sided;
    if (v.unlit) m.unlit = *v.unlit;
    m.name += " (" + name + ")";
    s.materials.push_back(std::move(m));
    Primitive copy = s.primitives[p];
    copy.material = static_cast<uint32_t>(s.materials.size() - 1);
    s.primitives.push_back(copy);
    return overrides_[key] = static_cast<uint32_t>(s.primitives.size() - 1);
  }

  void place(const Placement& p, const glm::mat4& parent, const std::string& inherited_material,
             const std::string& name) {
    const glm::mat4 world = parent * p.transform;
    const std::string material = p.material.empty() ? inherited_material : p.material;
    if (!p.prefab.empty()) {
      const auto it = d_.prefabs.find(p.prefab);
      if (it == d_.prefabs.end()) fail(p.path + ".prefab", "no prefab named '" + p.prefab + "' in $.prefabs");
      for (const std::string& open : stack_)
        if (open == p.prefab) {
          std::string chain;
          for (const std::string& s : stack_) chain += s + " -> ";
          fail(p.path + ".prefab", "prefab '" + p.prefab + "' contains itself (" + chain + p.prefab + ")");
        }
      stack_.push_back(p.prefab);
      for (const Placement& child : it->second)
        place(child, world, material, name.empty() ? child.name : name + "/" + (child.name.empty() ? child.model : child.name));
      stack_.pop_back();
      return;
    }
    const ModelDraws& md = model(p.model, p.path);
    SceneObject obj;
    obj.name = name.empty() ? p.model : name;
    obj.first_draw = static_cast<uint32_t>(out_.scene.draws.size());
    if (out_.objects.size() + 1 > k_max_scene_objects)
      fail(p.path, "the scene expands to more than " + std::to_string(k_max_scene_objects) + " objects");
    if (out_.scene.draws.size() + md.draws.size() > k_max_scene_draws)
      fail(p.path, "the scene expands to more than " + std::to_string(k_max_scene_draws) + " draws");
    for (const Draw& d : md.draws) {
      Draw placed = d;
      placed.world = world * d.world;
      placed.flips_winding = glm::determinant(glm::mat3(placed.world)) < 0.0f;
      if (!material.empty()) placed.primitive = overridden(d.primitive, material, p.path);
      out_.scene.bounds.extend(out_.scene.primitives[placed.primitive].bounds.transformed(placed.world));
      out_.scene.draws.push_back(placed);
    }
    obj.draw_count = static_cast<uint32_t>(md.draws.size());
    out_.objects.push_back(obj);
  }

  void expand_set(const InstanceSet& s) {
    Random rng{s.seed};
    for (uint64_t i = 0; i < s.count; ++i) {
      const glm::vec3 pos(rng.uniform(s.min.x, s.max.x), rng.uniform(s.min.y, s.max.y), rng.uniform(s.min.z, s.max.z));
      const float yaw = glm::radians(rng.uniform(s.yaw_deg.x, s.yaw_deg.y));
      const float scale = rng.uniform(s.scale.x, s.scale.y);
      glm::mat4 m = glm::translate(glm::mat4(1.0f), pos);
      m = glm::rotate(m, yaw, glm::vec3(0, 1, 0));
      m = glm::scale(m, glm::vec3(scale));
      const std::string base = s.what.name.empty() ? (s.what.model.empty() ? s.what.prefab : s.what.model) : s.what.name;
      place(s.what, m, "", base + "#" + std::to_string(i));
    }
  }

  const Description& d_;
  std::filesystem::path base_;
  SceneFile out_;
  std::map<std::string, ModelDraws> loaded_;
  std::map<std::pair<uint32_t, std::string>, uint32_t> overrides_;
  std::vector<std::string> stack_;
};

}  // namespace

SceneFile compose(const Description& d, const std::filesystem::path& base_dir) {
  SceneFile f = Composer(d, base_dir).run();
  if (f.scene.draws.empty()) throw SceneError(d.file + ": $: the scene has nothing to draw");
  return f;
}

}  // namespace skyglass::scene::file

namespace skyglass::scene {

const NamedView& SceneFile::view(const std::string& name) const {
  for (const NamedView& v : views)
    if (v.name == name) return v;
  std::string list;
  for (const NamedView& v : views) list += (list.empty() ? "" : ", ") + v.name;
  throw SceneError(source + ": no view named '" + name + "' (views: " + list + ")");
}

SceneFile load_scene_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw SceneError("scene file not found: " + name + " (check the path and the working directory)");
  std::ifstream in(path, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (!in && !in.eof()) throw SceneError("cannot read scene file " + name);
  return file::compose(file::parse(text, name), path.parent_path());
}

}  // namespace skyglass::scene
