#include "tools/scenegen/scene_layouts.hpp"

#include "engine/scene/scene.hpp"

#include <cmath>
#include <iterator>
#include <map>
#include <string>

namespace skyglass::scenegen {
namespace {

using nlohmann::json;

constexpr float k_tile = 6.0f;  // Kenney tiles are 1 unit; 6 m streets and houses

std::string rel(const LayoutInputs& in, const std::filesystem::path& p) {
  return std::filesystem::relative(p, in.out_dir).generic_string();
}

json vec(float x, float y, float z) { return json::array({x, y, z}); }

json place(const std::string& model, glm::vec3 t, float yaw_deg = 0, glm::vec3 scale = glm::vec3(1),
           float pitch_deg = 0) {
  json tr = {{"translation", vec(t.x, t.y, t.z)}};
  if (yaw_deg != 0 || pitch_deg != 0) tr["rotation_deg"] = vec(pitch_deg, yaw_deg, 0);
  if (scale != glm::vec3(1)) tr["scale"] = vec(scale.x, scale.y, scale.z);
  return {{"model", model}, {"transform", tr}};
}

json prefab(const std::string& name, glm::vec3 t, float yaw_deg = 0) {
  json j = place("", t, yaw_deg);
  j.erase("model");
  j["prefab"] = name;
  return j;
}

json view(const std::string& name, glm::vec3 eye, glm::vec3 at, float fov = 60, float far = 0) {
  json v = {{"name", name}, {"position", vec(eye.x, eye.y, eye.z)}, {"look_at", vec(at.x, at.y, at.z)}, {"yfov_deg", fov}};
  if (far > 0) v["far"] = far;
  return v;
}

// Bounds of a model as the loader sees it (generation-time only).
scene::Aabb bounds_of(const std::filesystem::path& p) { return scene::load_gltf(p).bounds; }

// A house: a Kenney building scaled to street size with two BLEND windows
// on its +Z face (which the layout turns towards the street).
json house_prefab(const scene::Aabb& b) {
  const glm::vec3 size = b.extent() * k_tile, lo = b.min * k_tile;
  json parts = json::array();
  parts.push_back(place("building", glm::vec3(0), 0, glm::vec3(k_tile)));
  const float w = size.x * 0.22f;
  for (float side : {-0.25f, 0.25f})
    parts.push_back(place("window", {lo.x + size.x * (0.5f + side), lo.y + size.y * 0.45f, lo.z + size.z + 0.03f}, 0,
                          glm::vec3(w, w, 1)));
  return parts;
}

// A car: the body scaled to about 4.5 m long plus a BLEND windshield and two
// side windows. Bodies are oriented along their longer horizontal axis; the
// glass is placed from the body's bounds (approximate, not the model's own glass).
json car_prefab(const std::string& body, const scene::Aabb& b) {
  const glm::vec3 e = b.extent();
  const bool along_z = e.z >= e.x;
  const float s = 4.5f / std::max(e.x, e.z);
  const glm::vec3 size = e * s, lo = b.min * s;
  json parts = json::array();
  parts.push_back(place(body, glm::vec3(0), along_z ? 0.0f : 90.0f, glm::vec3(s)));
  const float width = along_z ? size.x : size.z, length = along_z ? size.z : size.x;
  const float cx = along_z ? lo.x + size.x / 2 : -(lo.z + size.z / 2);
  const float y = lo.y + size.y * 0.72f;
  parts.push_back(place("windshield", {cx, y, length * 0.12f}, 0, glm::vec3(width * 0.8f, size.y * 0.3f, 1), -30));
  for (float side : {-0.5f, 0.5f})
    parts.push_back(place("side_window", {cx + side * width * 1.01f, y, -length * 0.05f}, 90,
                          glm::vec3(length * 0.35f, size.y * 0.25f, 1)));
  return parts;
}

json base_scene(const LayoutInputs& in) {
  const auto a = in.assets_dir, g = in.generated_dir;
  json models = {{"grass", rel(in, a / "KenneyCityBuilder/grass.glb")},
                 {"road", rel(in, a / "KenneyCityBuilder/road-straight.glb")},
                 {"road_lights", rel(in, a / "KenneyCityBuilder/road-straight-lightposts.glb")},
                 {"crossing", rel(in, a / "KenneyCityBuilder/road-intersection.glb")},
                                  {"milk_truck", rel(in, a / "CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb")},
                 {"tree", rel(in, g / "tree.gltf")},
                 {"tree_blend", rel(in, g / "tree_blend.gltf")},
                 {"fence_picket", rel(in, g / "fence_picket.gltf")},
                 {"fence_chainlink", rel(in, g / "fence_chainlink.gltf")},
                 {"window", rel(in, g / "window.gltf")},
                 {"windshield", rel(in, g / "windshield.gltf")},
                 {"side_window", rel(in, g / "side_window.gltf")}};
  json prefabs = json::object();
  for (const char* b : {"building-small-a", "building-small-b", "building-small-c", "building-small-d"}) {
    const auto path = a / "KenneyCityBuilder" / (std::string(b) + ".glb");
    models[b] = rel(in, path);
    json parts = house_prefab(bounds_of(path));
    parts[0]["model"] = b;
    prefabs[std::string("house_") + b] = parts;
  }
  for (const char* c : {"green", "purple", "red", "yellow"}) {
    const std::string name = std::string("truck_") + c;
    const auto path = a / "KenneyRacingKit" / ("vehicle-truck-" + std::string(c) + ".glb");
    models[name] = rel(in, path);
    prefabs["car_" + name] = car_prefab(name, bounds_of(path));
  }
  prefabs["car_milk_truck"] = car_prefab("milk_truck", bounds_of(a / "CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb"));
  return {{"skyglass_scene", 1}, {"models", models}, {"prefabs", prefabs}};
}

const char* k_houses[] = {"house_building-small-a", "house_building-small-b", "house_building-small-c",
                          "house_building-small-d"};
const char* k_cars[] = {"car_truck_green", "car_truck_purple", "car_truck_red", "car_truck_yellow"};

}  // namespace

json village_scene(const LayoutInputs& in) {
  json s = base_scene(in);
  json inst = json::array();
  // 36 x 36 ground tiles; a north-south and an east-west street cross at the origin.
  const int n = 36;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const float x = (float(i) - n / 2 + 0.5f) * k_tile, z = (float(j) - n / 2 + 0.5f) * k_tile;
      const bool ns = i == n / 2, ew = j == n / 2 && i < n / 2 + 6;
      const char* model = ns && ew ? "crossing" : ns ? ((j % 4) ? "road" : "road_lights") : ew ? "road" : "grass";
      inst.push_back(place(model, {x, 0, z}, ew && !ns ? 90.0f : 0.0f, glm::vec3(k_tile, 1, k_tile)));
    }
  const float sx = 0.5f * k_tile, sz = 0.5f * k_tile;  // street centre lines
  // 28 houses facing the streets, each with a picket fence behind it.
  int h = 0;
  for (int k = -7; k <= 7; ++k) {
    if (k == 0) continue;
    const float along = float(k) * 2.2f * k_tile;
    for (int side : {-1, 1}) {
      if (h >= 28) break;
      const bool on_ns = h % 2 == 0;
      const float off = float(side) * 2.0f * k_tile;
      const glm::vec3 pos = on_ns ? glm::vec3(sx + off, 0, along) : glm::vec3(along - 4 * k_tile, 0, sz + off);
      // Turn the windowed +Z face towards the street.
      const float yaw = on_ns ? (side < 0 ? 90.0f : -90.0f) : (side < 0 ? 0.0f : 180.0f);
      inst.push_back(prefab(k_houses[h % 4], pos, yaw));
      for (int f = 0; f < 3; ++f) {
        glm::vec3 fp = pos;
        if (on_ns) fp += glm::vec3(float(side) * 1.2f * k_tile, 0, (float(f) - 1.5f) * 4.0f);
        else fp += glm::vec3((float(f) - 1.5f) * 4.0f, 0, float(side) * 1.2f * k_tile);
        inst.push_back(place("fence_picket", fp, on_ns ? 90.0f : 0.0f));
      }
      ++h;
    }
  }
  // 24 parked cars along the north-south street.
  for (int c = 0; c < 24; ++c) {
    const float z = (float(c / 2) - 6.0f) * 9.0f + 3.0f;
    inst.push_back(prefab(c % 5 == 4 ? "car_milk_truck" : k_cars[c % 4], {sx + (c % 2 ? 2.2f : -2.2f), 0, z},
                          c % 2 ? 180.0f : 0.0f));
  }
  // A chain-link fence along the forest edge (x = 36 m), 40 segments.
  for (int f = 0; f < 40; ++f) inst.push_back(place("fence_chainlink", {36.0f, 0, -80.0f + 4.0f * float(f)}, 90));
  // A small grove of trees with blended (soft-edged) leaves, away from the
  // streets: the "leaves" view looks up through it into the sky, the paper's
  // leaves case (the forest's leaves are alpha-tested, identical in every technique).
  const glm::vec3 grove[] = {{-30, 0, -36}, {-26.5f, 0, -39}, {-33.5f, 0, -40.5f}, {-29, 0, -44}, {-24, 0, -34.5f},
                             {-35, 0, -35}};
  for (size_t t = 0; t < std::size(grove); ++t) inst.push_back(place("tree_blend", grove[t], 37.0f * float(t)));
  s["instances"] = inst;
  s["instance_sets"] = json::array({{{"name", "forest"},
                                     {"model", "tree"},
                                     {"count", 400},
                                     {"seed", 20240621},
                                     {"region", {{"min", vec(40, 0, -100)}, {"max", vec(104, 0, 100)}}},
                                     {"yaw_deg", {0, 360}},
                                     {"scale_range", {0.8, 1.4}}}});
  s["views"] = json::array({
      view("overview", {-60, 150, 190}, {0, 0, 0}, 50),
      view("aerial_forest", {70, 90, 0}, {72, 0, 0}, 75),
      view("street_north", {sx - 1.5f, 1.6f, -60}, {sx - 1.5f, 1.6f, 40}, 60),
      view("street_south", {sx + 1.5f, 1.6f, 60}, {sx + 1.5f, 1.6f, -40}, 60),
      view("street_east", {-80, 1.6f, sz}, {20, 1.6f, sz}, 60),
      view("crossing", {sx + 12, 8, sz + 12}, {sx, 0, sz}, 70),
      view("parked_cars", {sx, 3.0f, -20}, {sx, 0.5f, 10}, 55, 60),
      view("house_front", {sx, 1.7f, 2.2f * k_tile}, {sx - 2 * k_tile, 3, 2.2f * k_tile}, 50, 40),
      view("window_closeup", {sx - 7.5f, 3.0f, 2.2f * k_tile}, {sx - 12, 2.5f, 2.2f * k_tile}, 45, 30),
      view("fence_closeup", {33.0f, 1.2f, 0}, {37, 1.0f, 0}, 55, 40),
      view("forest_edge", {30, 1.7f, -20}, {60, 3, 10}, 60, 80),
      view("forest_inside", {70, 1.7f, 0}, {90, 2, 10}, 60, 60),
      view("leaves", {-29, 1.6f, -28}, {-29.5f, 5.5f, -40}, 60, 120),
      view("backyard", {sx + 2.5f * k_tile, 1.7f, -4.4f * k_tile}, {sx + 2.5f * k_tile, 1.5f, -2.2f * k_tile}, 60, 25),
  });
  s["sun"] = {{"date", "2024-06-21"}, {"time", "10:30"}, {"utc_offset_h", 2}, {"latitude_deg", 48.14}, {"longitude_deg", 11.58}};
  s["visibility_m"] = 30000;
  return s;
}

json traffic_scene(const LayoutInputs& in) {
  json s = base_scene(in);
  json inst = json::array();
  const int tiles = 80;  // 480 m of road, two tiles wide
  for (int t = 0; t < tiles; ++t) {
    const float z = (float(t) - tiles / 2 + 0.5f) * k_tile;
    for (float x : {-0.5f * k_tile, 0.5f * k_tile})
      inst.push_back(place(t % 5 ? "road" : "road_lights", {x, 0, z}, 0, glm::vec3(k_tile, 1, k_tile)));
  }
  // 40 houses on each side, windows towards the road.
  for (int k = 0; k < 40; ++k) {
    const float z = (float(k) - 20.0f) * 12.0f;
    inst.push_back(prefab(k_houses[k % 4], {-3.0f * k_tile, 0, z}, 90));
    inst.push_back(prefab(k_houses[(k + 2) % 4], {3.0f * k_tile, 0, z}, -90));
  }
  // Three lanes of traffic, two thirds milk trucks (the heavier model).
  const float lanes[] = {-4.5f, -1.5f, 2.5f};
  for (int l = 0; l < 3; ++l)
    for (int c = 0; c < 45; ++c) {
      const float z = (float(c) - 22.5f) * 10.0f + float(l) * 2.1f;
      const char* car = (c + l) % 3 == 2 ? k_cars[(c + l) % 4] : "car_milk_truck";
      inst.push_back(prefab(car, {lanes[l], 0, z}, l == 2 ? 180.0f : 0.0f));
    }
  // The ego car's glass: the camera of view "windshield" sits behind it.
  inst.push_back(place("windshield", {-1.5f, 1.35f, -249.25f}, 0, glm::vec3(1.5f, 0.8f, 1), 0));
  for (float side : {-0.75f, 0.75f}) inst.push_back(place("side_window", {-1.5f + side, 1.3f, -250.3f}, 90, glm::vec3(1.2f, 0.5f, 1)));
  s["instances"] = inst;
  s["views"] = json::array({
      view("road_ahead", {-1.5f, 1.6f, -200}, {-1.5f, 1.2f, 0}, 60),
      view("oncoming", {2.5f, 1.6f, 200}, {2.5f, 1.2f, 0}, 60),
      view("overpass", {0, 14, -120}, {0, 0, 0}, 60),
      view("sidewalk", {-9, 1.7f, -60}, {2, 1.0f, 20}, 70),
      view("windshield", {-1.5f, 1.25f, -250.0f}, {-1.5f, 1.15f, -200}, 60),
  });
  s["sun"] = {{"direction", vec(0.3f, 0.8f, 0.5f)}};
  return s;
}

json teapots_scene(const LayoutInputs& in) {
  json s = {{"skyglass_scene", 1}, {"models", {{"teapot", rel(in, in.assets_dir / "Teapot/teapot.gltf")}}}};
  const char* names[] = {"red", "green", "blue", "cyan", "magenta", "yellow"};
  const glm::vec4 colours[] = {{1, 0, 0, 0.4f}, {0, 1, 0, 0.4f}, {0, 0, 1, 0.4f},
                               {0, 1, 1, 0.4f}, {1, 0, 1, 0.4f}, {1, 1, 0, 0.4f}};
  json materials = json::object();
  for (int i = 0; i < 6; ++i)
    materials[names[i]] = {{"base_color", {colours[i].r, colours[i].g, colours[i].b, colours[i].a}},
                           {"alpha_mode", "BLEND"},
                           {"double_sided", true},
                           {"roughness", 0.3}};
  s["materials"] = materials;
  // 4 x 3 x 4 teapots 3.2 m long, 2.2 m apart: every one overlaps its neighbours.
  json inst = json::array();
  int k = 0;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 3; ++y)
      for (int z = 0; z < 4; ++z, ++k) {
        json t = place("teapot", {float(x) * 2.2f - 3.3f, float(y) * 1.3f, float(z) * 2.2f - 3.3f}, float(k * 37 % 360),
                       glm::vec3(0.05f));
        t["material"] = names[k % 6];
        inst.push_back(t);
      }
  s["instances"] = inst;
  s["views"] = json::array({view("front", {0, 2, 14}, {0, 1.3f, 0}, 50), view("above", {6, 12, 8}, {0, 1, 0}, 50)});
  s["sun"] = {{"direction", vec(0.4f, 0.8f, 0.45f)}};
  return s;
}

}  // namespace skyglass::scenegen
