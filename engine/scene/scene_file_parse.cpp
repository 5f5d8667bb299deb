// Scene file JSON -> file::Description. Every member is checked for type and
// shape, unknown members are refused, and each message carries the JSON path.
#include "engine/scene/json_reader.hpp"
#include "engine/scene/scene_file_desc.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cctype>
#include <cmath>

namespace skyglass::scene::file {
namespace {

using json::Node;

constexpr int k_version = 1;

glm::mat4 euler_deg(glm::vec3 deg) {
  // Rotate about X, then Y, then Z (world axes): R = Rz * Ry * Rx.
  const glm::vec3 r = glm::radians(deg);
  glm::mat4 m(1.0f);
  m = glm::rotate(m, r.z, glm::vec3(0, 0, 1));
  m = glm::rotate(m, r.y, glm::vec3(0, 1, 0));
  return glm::rotate(m, r.x, glm::vec3(1, 0, 0));
}

glm::mat4 transform(const Node& n) {
  n.only_keys({"translation", "rotation", "rotation_deg", "scale", "matrix"});
  if (const auto m = n.find("matrix")) {
    if (n.has("translation") || n.has("rotation") || n.has("rotation_deg") || n.has("scale"))
      m->fail("'matrix' cannot be combined with translation, rotation or scale");
    const auto v = m->numbers(16);
    glm::mat4 out;
    for (int i = 0; i < 16; ++i) glm::value_ptr(out)[i] = static_cast<float>(v[static_cast<std::size_t>(i)]);
    return out;  // column-major, like glTF
  }
  glm::mat4 out(1.0f);
  if (const auto t = n.find("translation")) out = glm::translate(out, t->vec3());
  if (n.has("rotation") && n.has("rotation_deg")) n.at("rotation").fail("give 'rotation' or 'rotation_deg', not both");
  if (const auto r = n.find("rotation")) {
    const glm::vec4 q = r->vec4();  // x, y, z, w like glTF
    const float len = glm::length(q);
    if (!(len > 1e-6f)) r->fail("expected a unit quaternion [x, y, z, w], got a zero one");
    out = out * glm::mat4_cast(glm::quat(q.w / len, q.x / len, q.y / len, q.z / len));
  }
  if (const auto r = n.find("rotation_deg")) out = out * euler_deg(r->vec3());
  if (const auto s = n.find("scale")) {
    glm::vec3 v;
    if (s->value().is_number()) {
      v = glm::vec3(static_cast<float>(s->number()));
    } else {
      if (!s->value().is_array() || s->value().size() != 3)
        s->fail("expected a number or an array of 3 numbers");
      v = s->vec3();
    }
    if (v.x == 0.0f || v.y == 0.0f || v.z == 0.0f) s->fail("a scale of 0 collapses the model; use a non-zero scale");
    out = glm::scale(out, v);
  }
  return out;
}

std::string name_of(const Node& n) {
  const std::string s = n.string();
  if (s.empty()) n.fail("expected a non-empty name");
  return s;
}

Placement placement(const Node& n, const std::vector<std::string>& extra_keys = {}) {
  std::vector<std::string> keys = {"name", "model", "prefab", "material", "transform"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  n.only_keys(keys);
  Placement p;
  p.path = n.path();
  if (const auto v = n.find("name")) p.name = name_of(*v);
  if (n.has("model") == n.has("prefab")) n.fail("give exactly one of 'model' or 'prefab'");
  if (const auto v = n.find("model")) p.model = name_of(*v);
  if (const auto v = n.find("prefab")) p.prefab = name_of(*v);
  if (const auto v = n.find("material")) p.material = name_of(*v);
  if (const auto v = n.find("transform")) p.transform = transform(*v);
  return p;
}

std::vector<Placement> placements(const Node& n) {
  std::vector<Placement> out;
  for (std::size_t i = 0; i < n.array_size(); ++i) out.push_back(placement(n.at(i)));
  return out;
}

glm::vec2 range(const Node& n) {
  const auto v = n.numbers(2);
  if (v[0] > v[1]) n.fail("expected [min, max] with min <= max");
  return glm::vec2(glm::dvec2(v[0], v[1]));
}

InstanceSet instance_set(const Node& n) {
  InstanceSet s;
  s.what = placement(n, {"count", "seed", "region", "yaw_deg", "scale_range"});
  s.count = n.at("count").count(k_max_set_count);
  if (const auto v = n.find("seed")) s.seed = v->count(UINT64_MAX);
  const Node region = n.at("region");
  region.only_keys({"min", "max"});
  s.min = region.at("min").vec3();
  s.max = region.at("max").vec3();
  if (s.min.x > s.max.x || s.min.y > s.max.y || s.min.z > s.max.z) region.fail("expected min <= max on every axis");
  if (const auto v = n.find("yaw_deg")) s.yaw_deg = range(*v);
  if (const auto v = n.find("scale_range")) {
    s.scale = range(*v);
    if (s.scale.x <= 0.0f) v->fail("scales must be positive");
  }
  return s;
}

MaterialOverride material_override(const Node& n) {
  n.only_keys({"base_color", "alpha_mode", "alpha_cutoff", "metallic", "roughness", "emissive", "double_sided", "unlit"});
  MaterialOverride m;
  if (const auto v = n.find("base_color")) m.base_color = v->vec4();
  if (const auto v = n.find("alpha_mode")) {
    const std::string s = v->string();
    if (s == "OPAQUE") m.alpha_mode = AlphaMode::Opaque;
    else if (s == "MASK") m.alpha_mode = AlphaMode::Mask;
    else if (s == "BLEND") m.alpha_mode = AlphaMode::Blend;
    else v->fail("expected \"OPAQUE\", \"MASK\" or \"BLEND\", got \"" + s + "\"");
  }
  if (const auto v = n.find("alpha_cutoff")) m.alpha_cutoff = static_cast<float>(v->number_in(0, 1));
  if (const auto v = n.find("metallic")) m.metallic = static_cast<float>(v->number_in(0, 1));
  if (const auto v = n.find("roughness")) m.roughness = static_cast<float>(v->number_in(0, 1));
  if (const auto v = n.find("emissive")) m.emissive = v->vec3();
  if (const auto v = n.find("double_sided")) m.double_sided = v->boolean();
  if (const auto v = n.find("unlit")) m.unlit = v->boolean();
  return m;
}

NamedView view(const Node& n) {
  n.only_keys({"name", "position", "look_at", "up", "orientation", "yfov_deg", "near", "far"});
  NamedView v;
  v.name = name_of(n.at("name"));
  v.camera.name = v.name;
  const glm::vec3 eye = n.at("position").vec3();
  if (n.has("look_at") == n.has("orientation")) n.fail("give exactly one of 'look_at' or 'orientation'");
  if (const auto target = n.find("look_at")) {
    const glm::vec3 at = target->vec3();
    const glm::vec3 up = n.has("up") ? n.at("up").vec3() : glm::vec3(0, 1, 0);
    const glm::vec3 dir = at - eye;
    if (glm::length(dir) < 1e-6f) target->fail("look_at must differ from position");
    if (glm::length(up) < 1e-6f || glm::length(glm::cross(glm::normalize(dir), glm::normalize(up))) < 1e-4f)
      (n.has("up") ? n.at("up") : *target).fail("the up vector must not be parallel to the view direction");
    v.camera.world = glm::inverse(glm::lookAt(eye, at, up));
  } else {
    const Node o = n.at("orientation");
    o.only_keys({"yaw_deg", "pitch_deg", "roll_deg"});
    // yaw about +Y (0 looks down -Z), then pitch (up is positive), then roll.
    const auto angle = [&](const char* k) { return o.has(k) ? static_cast<float>(o.at(k).number()) : 0.0f; };
    glm::mat4 m = glm::translate(glm::mat4(1.0f), eye);
    m = glm::rotate(m, glm::radians(angle("yaw_deg")), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(angle("pitch_deg")), glm::vec3(1, 0, 0));
    v.camera.world = glm::rotate(m, glm::radians(angle("roll_deg")), glm::vec3(0, 0, 1));
  }
  v.camera.yfov = glm::radians(static_cast<float>(n.has("yfov_deg") ? n.at("yfov_deg").number_in(1, 170) : 60.0));
  v.camera.znear = static_cast<float>(n.has("near") ? n.at("near").number_in(1e-6, 1e9) : 0.1);
  v.camera.zfar = static_cast<float>(n.has("far") ? n.at("far").number_in(0, 1e12) : 0.0);
  if (v.camera.zfar != 0.0f && v.camera.zfar <= v.camera.znear) n.at("far").fail("far must be 0 (infinite) or > near");
  return v;
}

bool digits(const std::string& s, std::size_t at, std::size_t n) {
  if (at + n > s.size()) return false;
  for (std::size_t i = at; i < at + n; ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

SunSpec sun(const Node& n) {
  n.only_keys({"direction", "date", "time", "utc_offset_h", "latitude_deg", "longitude_deg"});
  SunSpec s;
  if (n.has("direction") == n.has("date"))
    n.fail("give either 'direction' or 'date' + 'time' + 'latitude_deg' + 'longitude_deg'");
  if (const auto d = n.find("direction")) {
    const glm::vec3 v = d->vec3();
    if (glm::length(v) < 1e-6f) d->fail("the direction must not be zero");
    s.direction = glm::normalize(v);
    return s;
  }
  const Node date = n.at("date"), time = n.at("time");
  s.date = date.string();
  if (s.date.size() != 10 || !digits(s.date, 0, 4) || s.date[4] != '-' || !digits(s.date, 5, 2) || s.date[7] != '-' ||
      !digits(s.date, 8, 2))
    date.fail("expected a date \"YYYY-MM-DD\", got \"" + s.date + "\"");
  s.time = time.string();
  if ((s.time.size() != 5 && s.time.size() != 8) || !digits(s.time, 0, 2) || s.time[2] != ':' || !digits(s.time, 3, 2) ||
      (s.time.size() == 8 && (s.time[5] != ':' || !digits(s.time, 6, 2))))
    time.fail("expected a time \"HH:MM\" or \"HH:MM:SS\", got \"" + s.time + "\"");
  s.latitude_deg = n.at("latitude_deg").number_in(-90, 90);
  s.longitude_deg = n.at("longitude_deg").number_in(-180, 180);
  if (const auto v = n.find("utc_offset_h")) s.utc_offset_hours = v->number_in(-14, 14);
  return s;
}

}  // namespace

Description parse(const std::string& text, const std::string& file) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number too large for a double
    // (e.g. 1e999, found by fuzz_scene_file).
    throw SceneError(file + ": not valid JSON: " + e.what());
  }
  const Node root(doc, "$", file);
  root.only_keys({"skyglass_scene", "models", "materials", "prefabs", "instances", "instance_sets", "views", "sun",
                  "atmosphere", "visibility_m", "exposure", "comment"});
  const Node version = root.at("skyglass_scene");
  if (version.count(1000) != k_version)
    version.fail("unsupported scene file version; this Skyglass reads version " + std::to_string(k_version));

  Description d;
  d.file = file;
  const Node models = root.at("models");
  models.expect_object();
  for (auto it = models.value().begin(); it != models.value().end(); ++it) {
    const Node m(it.value(), models.path() + "." + it.key(), file);
    d.models[it.key()] = m.string();
    d.model_paths[it.key()] = m.path();
  }
  if (const auto mats = root.find("materials")) {
    mats->expect_object();
    for (auto it = mats->value().begin(); it != mats->value().end(); ++it)
      d.materials[it.key()] = material_override(Node(it.value(), mats->path() + "." + it.key(), file));
  }
  if (const auto prefabs = root.find("prefabs")) {
    prefabs->expect_object();
    for (auto it = prefabs->value().begin(); it != prefabs->value().end(); ++it) {
      const Node p(it.value(), prefabs->path() + "." + it.key(), file);
      d.prefabs[it.key()] = placements(p);
      d.prefab_paths[it.key()] = p.path();
    }
  }
  if (const auto v = root.find("instances")) d.instances = placements(*v);
  if (const auto sets = root.find("instance_sets"))
    for (std::size_t i = 0; i < sets->array_size(); ++i) d.sets.push_back(instance_set(sets->at(i)));
  if (d.instances.empty() && d.sets.empty()) root.fail("the scene places nothing: add 'instances' or 'instance_sets'");

  const Node views = root.at("views");
  for (std::size_t i = 0; i < views.array_size(); ++i) {
    NamedView v = view(views.at(i));
    for (const NamedView& other : d.views)
      if (other.name == v.name) views.at(i).at("name").fail("a view named '" + v.name + "' already exists");
    d.views.push_back(std::move(v));
  }
  if (d.views.empty()) views.fail("expected at least one view");
  if (const auto v = root.find("sun")) d.sun = sun(*v);
  if (const auto a = root.find("atmosphere")) {
    a->expect_object();
    for (auto it = a->value().begin(); it != a->value().end(); ++it)
      d.atmosphere[it.key()] = Node(it.value(), a->path() + "." + it.key(), file).number();
  }
  if (const auto v = root.find("visibility_m")) d.visibility_m = v->number_in(1, 1e9);
  if (const auto v = root.find("exposure")) {
    if (v->value().is_string()) {
      if (v->string() != "auto") v->fail("expected an EV100 number or \"auto\", got \"" + v->string() + "\"");
      d.exposure_auto = true;
    } else {
      d.exposure_ev100 = v->number_in(-20, 30);
    }
  }
  return d;
}

}  // namespace skyglass::scene::file
