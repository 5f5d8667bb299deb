#include "tools/cli/engine_request.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace skyglass::cli {
namespace {

Vec3 vec3(const std::array<float, 3>& v) {
  return Vec3{v[0], v[1], v[2]};
}

std::string names_of(const std::vector<SceneView>& views, SceneView::Source source) {
  std::string names;
  for (const SceneView& v : views)
    if (v.source == source) names += (names.empty() ? "" : ", ") + v.name;
  return names.empty() ? "none" : names;
}

}  // namespace

EngineOptions engine_options(const Options& o) {
  EngineOptions e = EngineOptions::from_environment();
  e.width = o.width;
  e.height = o.height;
  const std::optional<Transparency> technique = transparency_from_name(o.transparency);
  if (!technique) throw std::invalid_argument("unknown transparency technique '" + o.transparency + "'");
  e.transparency = *technique;
  e.transparency_knobs = o.transparency_knobs;
  e.shadows.enabled = o.shadows;
  if (o.shadow_cascades) e.shadows.cascades = *o.shadow_cascades;
  if (o.shadow_resolution) e.shadows.resolution = *o.shadow_resolution;
  if (o.shadow_distance_m) e.shadows.max_distance_m = *o.shadow_distance_m;
  if (o.shadow_filter)
    e.shadows.filter = *o.shadow_filter == "hard"  ? ShadowFilter::Hard
                       : *o.shadow_filter == "pcf" ? ShadowFilter::Pcf
                                                   : ShadowFilter::Pcss;
  e.texture_anisotropy = o.anisotropy;
  e.checks.frustum_culling = o.frustum_culling;
  e.checks.gbuffer_material_variants = o.gbuffer_variants;

  AtmosphereOptions& a = e.atmosphere;
  a.enabled = o.atmosphere;
  a.fast_luts = o.lut_preset == "fast";
  a.luts.orders = o.orders;
  a.luts.adaptive_epsilon = o.adaptive_epsilon;
  a.luts.max_orders = o.max_orders;
  a.luts.fp32_scattering = o.fp32_luts;
  a.luts.scattering_size = o.scattering_size;
  a.luts.density_size = o.density_size;
  a.luts.density_directions = o.density_directions;
  a.luts.wavelengths = o.wavelengths;
  a.luts.segments = o.segments;
  a.ground_altitude_m = o.altitude_offset_m;
  a.sky_path = o.sky_path == "fast" ? SkyPath::Fast : SkyPath::Full;
  if (o.sky_view_size) {
    a.sky_view_width = (*o.sky_view_size)[0];
    a.sky_view_height = (*o.sky_view_size)[1];
  }
  if (o.froxels) a.froxels = *o.froxels;
  a.sky_skipping = o.sky_skipping;
  a.split_lighting = o.split_lighting;
  if (o.lut_cache) e.lut_cache_dir = *o.lut_cache == "off" ? std::string() : *o.lut_cache;
  return e;
}

SceneView pick_view(const std::vector<SceneView>& views, const Options& o) {
  if (views.empty()) throw std::logic_error("pick_view: no scene loaded");
  if (o.eye) {
    const Vec3 eye = vec3(*o.eye), target = vec3(*o.look_at);
    const double dx = target[0] - eye[0], dy = target[1] - eye[1], dz = target[2] - eye[2];
    const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (length < 1e-6) throw std::runtime_error("--eye and --look-at must differ");
    // Straight up or down: roll the camera so that -Z is up in the image.
    const Vec3 up = std::abs(dy / length) > 0.999 ? Vec3{0, 0, -1} : Vec3{0, 1, 0};
    SceneView v;
    v.name = "--eye";
    v.pose = CameraPose::look_at(eye, target, up);
    v.vertical_fov_rad = double(o.fov_deg) * std::numbers::pi / 180.0;
    v.far_m = 0.0;  // infinite: outdoor views reach the horizon
    return v;
  }
  if (!o.view.empty()) {
    for (const SceneView& v : views)
      if (v.source == SceneView::Source::SceneFile && v.name == o.view) return v;
    throw std::runtime_error("--view '" + o.view + "': the scene file has the views " +
                             names_of(views, SceneView::Source::SceneFile));
  }
  if (o.camera) {
    uint32_t index = 0;
    for (const SceneView& v : views)
      if (v.source == SceneView::Source::GltfCamera && index++ == *o.camera) return v;
    throw std::runtime_error("--camera " + std::to_string(*o.camera) + ": the scene has " + std::to_string(index) +
                             " camera(s)");
  }
  return views.front();
}

FrameRequest frame_request(const Options& o, const SceneView& view) {
  FrameRequest r;
  r.pose = view.pose;
  r.vertical_fov_rad = view.vertical_fov_rad;
  r.near_m = view.near_m;
  r.far_m = view.far_m;
  if (!o.time_iso.empty())
    r.solar_time = SolarTime{o.time_iso, *o.latitude_deg, *o.longitude_deg};
  else if (o.sun_elevation_deg)
    r.sun_direction = sun_direction(*o.sun_elevation_deg, o.sun_azimuth_deg);
  if (o.auto_exposure) {
    r.exposure.mode = ExposureMode::Auto;
  } else if (o.exposure_ev100) {
    r.exposure.mode = ExposureMode::Ev100;
    r.exposure.value = *o.exposure_ev100;
  }
  r.visibility_km = o.visibility_km;
  r.outputs = Outputs{
      .linear_rgba32f = true, .linear_rgba16f = false, .distance = true, .tonemapped_rgba8 = !o.out_png.empty()};
  r.time_each_pass = o.timings;
  return r;
}

}  // namespace skyglass::cli
