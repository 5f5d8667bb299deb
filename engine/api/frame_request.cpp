#include "engine/api/frame_request.hpp"

#include "engine/atmosphere/atmosphere_overrides.hpp"
#include "engine/sun/solar_position.hpp"
#include "passes/shadow_cascades.hpp"
#include "passes/transparency/technique_registry.hpp"
#include "skyglass/error.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace skyglass::api {
namespace {

[[noreturn]] void invalid(const std::string& what) {
  throw Error(ErrorCode::InvalidRequest, what);
}

bool finite(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
glm::dvec3 to_glm(const Vec3& v) {
  return {v[0], v[1], v[2]};
}

std::string str(const Vec3& v) {
  std::ostringstream s;
  s << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return s.str();
}

glm::dquat rotation_of(const CameraPose& pose) {
  const Quat& q = pose.orientation;
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!std::isfinite(norm) || norm < 1e-9)
    invalid("FrameRequest.pose.orientation must be a unit quaternion (w, x, y, z); it has length " +
            std::to_string(norm));
  return glm::dquat(q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm);
}

// The sun at `t`; Error InvalidRequest naming `who` for a malformed time.
SunPosition solar(const SolarTime& t, const char* who) {
  try {
    const sun::SolarPosition p =
        sun::solar_position(sun::parse_iso8601(t.iso8601), sun::Observer{t.latitude_deg, t.longitude_deg});
    const glm::vec3 d = sun::sun_direction(p.apparent_elevation_deg, p.azimuth_deg - t.north_offset_deg);
    return SunPosition{p.apparent_elevation_deg, p.azimuth_deg, Vec3{d.x, d.y, d.z}};
  } catch (const std::exception& e) {
    invalid(std::string(who) + ": " + e.what());
  }
}

glm::vec3 sun_of_scene(const scene::SunSpec& sun) {
  if (sun.direction) return *sun.direction;
  return sun::sun_direction_at_local_time(sun.date, sun.time, sun.utc_offset_hours,
                                          sun::Observer{sun.latitude_deg, sun.longitude_deg});
}

}  // namespace

CameraPose pose_of(const glm::mat4& m) {
  glm::dmat3 r(m);
  for (int c = 0; c < 3; ++c) {
    const double len = glm::length(r[c]);
    if (len > 0.0) r[c] /= len;
  }
  const glm::dquat q = glm::quat_cast(r);
  return CameraPose{Vec3{m[3][0], m[3][1], m[3][2]}, Quat{q.w, q.x, q.y, q.z}};
}

glm::mat4 intrinsics_projection(const Intrinsics& k, uint32_t width, uint32_t height, float znear, float zfar) {
  // Clip x = ndc_x * w with w = -z_view and ndc_x = 2 (u + 0.5) / width - 1, where
  // u = fx x / (-z) + cx (view x right, y up; OpenCV's Y is -y): solve for the
  // matrix entries. The same for y with v down. Depth rows as the symmetric case.
  glm::mat4 p = scene::vulkan_perspective(1.0f, 1.0f, znear, zfar);
  const double w = width, h = height;
  p[0][0] = float(2.0 * k.fx / w);
  p[2][0] = float(1.0 - 2.0 * (k.cx + 0.5) / w);
  p[1][1] = float(-2.0 * k.fy / h);
  p[2][1] = float(1.0 - 2.0 * (k.cy + 0.5) / h);
  return p;
}

scene::ViewSetup view_of(const FrameRequest& r, uint32_t width, uint32_t height) {
  if (!finite(r.pose.position)) invalid("FrameRequest.pose.position must be finite, not " + str(r.pose.position));
  const glm::dquat q = rotation_of(r.pose);
  if (!(std::isfinite(r.near_m) && r.near_m > 0.0))
    invalid("FrameRequest.near_m must be > 0 (metres), not " + std::to_string(r.near_m));
  if (!(r.far_m == 0.0 || (std::isfinite(r.far_m) && r.far_m > r.near_m)) && !std::isinf(r.far_m))
    invalid("FrameRequest.far_m must be 0 (infinite) or greater than near_m (" + std::to_string(r.near_m) + "), not " +
            std::to_string(r.far_m));
  glm::dmat4 world = glm::mat4_cast(q);
  world[3] = glm::dvec4(to_glm(r.pose.position), 1.0);

  scene::ViewSetup v;
  v.view = glm::mat4(glm::inverse(world));
  v.position = glm::vec3(to_glm(r.pose.position));
  v.znear = float(r.near_m);
  v.zfar = std::isinf(r.far_m) ? 0.0f : float(r.far_m);
  if (r.intrinsics) {
    const Intrinsics& k = *r.intrinsics;
    if (!(std::isfinite(k.fx) && std::isfinite(k.fy) && k.fx > 0.0 && k.fy > 0.0))
      invalid("FrameRequest.intrinsics: fx and fy must be > 0 pixels, not " + std::to_string(k.fx) + ", " +
              std::to_string(k.fy));
    if (!(std::isfinite(k.cx) && std::isfinite(k.cy))) invalid("FrameRequest.intrinsics: cx and cy must be finite");
    v.yfov = float(2.0 * std::atan(0.5 * height / k.fy));
    v.projection = intrinsics_projection(k, width, height, v.znear, v.zfar);
  } else {
    if (!(std::isfinite(r.vertical_fov_rad) && r.vertical_fov_rad > 0.0 && r.vertical_fov_rad < std::numbers::pi))
      invalid("FrameRequest.vertical_fov_rad must be in (0, pi) radians, not " + std::to_string(r.vertical_fov_rad));
    v.yfov = float(r.vertical_fov_rad);
    v.projection = scene::vulkan_perspective(v.yfov, float(width) / float(height), v.znear, v.zfar);
  }
  return v;
}

atmosphere::LutSettings lut_settings_of(bool fast, const LutOptions& k) {
  atmosphere::LutSettings s = fast ? atmosphere::LutSettings::fast() : atmosphere::LutSettings{};
  const auto size4 = [](const std::array<uint32_t, 4>& v) {
    return atmosphere::ScatteringSize{v[0], v[1], v[2], v[3]};
  };
  if (k.orders && k.adaptive_epsilon)
    throw Error(ErrorCode::InvalidOptions, "LutOptions: give orders or adaptive_epsilon, not both");
  if (k.max_orders && !k.adaptive_epsilon)
    throw Error(ErrorCode::InvalidOptions, "LutOptions.max_orders needs adaptive_epsilon");
  if (k.orders) s.orders = *k.orders;
  if (k.adaptive_epsilon) {
    s.adaptive = true;
    s.epsilon = *k.adaptive_epsilon;
  }
  if (k.max_orders) s.max_orders = *k.max_orders;
  if (k.fp32_scattering) s.fp32_scattering = true;
  if (k.scattering_size) s.scattering = size4(*k.scattering_size);
  if (k.density_size) s.density = size4(*k.density_size);
  if (k.density_directions) s.density_directions = *k.density_directions;
  if (k.wavelengths) s.wavelengths = *k.wavelengths;
  if (k.segments) {
    s.single_segments = (*k.segments)[0];
    s.multiple_segments = (*k.segments)[1];
  }
  for (const auto& size : {k.transmittance_size, k.irradiance_size})
    if (size && ((*size)[0] > 4096 || (*size)[1] > 4096))
      throw Error(ErrorCode::InvalidOptions, "LutOptions: transmittance and irradiance sizes must be at most 4096");
  if (k.transmittance_size) {
    s.transmittance_width = (*k.transmittance_size)[0];
    s.transmittance_height = (*k.transmittance_size)[1];
  }
  if (k.irradiance_size) {
    s.irradiance_width = (*k.irradiance_size)[0];
    s.irradiance_height = (*k.irradiance_size)[1];
  }
  try {
    atmosphere::validate(s);
  } catch (const std::invalid_argument& e) {
    throw Error(ErrorCode::InvalidOptions, std::string("AtmosphereOptions.luts: ") + e.what());
  }
  return s;
}

LutOptions lut_options_of(const atmosphere::LutSettings& s) {
  const auto size4 = [](const atmosphere::ScatteringSize& z) {
    return std::array<uint32_t, 4>{z.r, z.mu, z.mu_s, z.nu};
  };
  LutOptions k;
  if (s.adaptive) {
    k.adaptive_epsilon = s.epsilon;
    k.max_orders = s.max_orders;
  } else {
    k.orders = s.orders;
  }
  k.fp32_scattering = s.fp32_scattering;
  k.scattering_size = size4(s.scattering);
  k.density_size = size4(s.density);
  k.density_directions = s.density_directions;
  k.wavelengths = s.wavelengths;
  k.segments = std::array<uint32_t, 2>{s.single_segments, s.multiple_segments};
  k.transmittance_size = std::array<uint32_t, 2>{s.transmittance_width, s.transmittance_height};
  k.irradiance_size = std::array<uint32_t, 2>{s.irradiance_width, s.irradiance_height};
  return k;
}

renderer::RenderConfig config_of(const EngineOptions& o) {
  const auto bad = [](const std::string& what) { throw Error(ErrorCode::InvalidOptions, what); };
  constexpr uint32_t k_max_size = 16384;
  if (o.width == 0 || o.height == 0 || o.width > k_max_size || o.height > k_max_size)
    bad("EngineOptions width and height must be in [1, 16384] pixels, not " + std::to_string(o.width) + "x" +
        std::to_string(o.height));
  const AtmosphereOptions& a = o.atmosphere;
  if (!(std::isfinite(a.ground_altitude_m) && a.ground_altitude_m >= -1e4 && a.ground_altitude_m <= 1e8))
    bad("EngineOptions.atmosphere.ground_altitude_m must be in [-10 km, 100 000 km], not " +
        std::to_string(a.ground_altitude_m));
  if (!(std::isfinite(a.visibility_km) && a.visibility_km >= 0.0))
    bad("EngineOptions.atmosphere.visibility_km must be >= 0 (0 = clear atmosphere)");
  if (a.sky_view_width < 2 || a.sky_view_height < 4 || a.sky_view_height % 2 != 0 || a.sky_view_width > 4096 ||
      a.sky_view_height > 4096)
    bad("AtmosphereOptions::sky_view_width/height must be 2..4096 wide and an even 4..4096 high");
  for (uint32_t n : a.froxels)
    if (n < 2 || n > 256) bad("AtmosphereOptions::froxels must be 2..256 on each axis");
  const passes::KnobValues knobs(o.transparency_knobs.begin(), o.transparency_knobs.end());
  try {
    (void)passes::resolve_knobs(o.transparency, knobs);  // the registry checks names and values
  } catch (const std::invalid_argument& e) {
    bad(std::string("EngineOptions.transparency_knobs: ") + e.what());
  }

  const ShadowOptions& sh = o.shadows;
  const auto in_range = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (sh.cascades < 1 || sh.cascades > SHADOW_MAX_CASCADES)
    bad("EngineOptions.shadows.cascades must be 1..4, not " + std::to_string(sh.cascades));
  if (sh.resolution < 256 || sh.resolution > 8192)
    bad("EngineOptions.shadows.resolution must be 256..8192 texels, not " + std::to_string(sh.resolution));
  if (int(sh.filter) < 0 || int(sh.filter) > 2) bad("EngineOptions.shadows.filter must be Hard, Pcf or Pcss");
  if (!in_range(sh.max_distance_m, 1.0, 1e5))
    bad("EngineOptions.shadows.max_distance_m must be 1..100000 m, not " + std::to_string(sh.max_distance_m));
  if (!in_range(sh.split_lambda, 0.0, 1.0)) bad("EngineOptions.shadows.split_lambda must be 0..1");
  if (!in_range(sh.normal_offset_texels, 0.0, 16.0) || !in_range(sh.depth_bias_texels, 0.0, 16.0))
    bad("EngineOptions.shadows.normal_offset_texels and depth_bias_texels must be 0..16");
  if (!in_range(sh.pcf_radius_texels, 0.5, 16.0)) bad("EngineOptions.shadows.pcf_radius_texels must be 0.5..16");
  if (!in_range(sh.pcss_max_radius_texels, 1.0, 64.0))
    bad("EngineOptions.shadows.pcss_max_radius_texels must be 1..64");

  renderer::RenderConfig c;
  c.width = o.width;
  c.height = o.height;
  c.lighting = a.enabled ? renderer::LightingMode::Atmosphere : renderer::LightingMode::Plain;
  c.luts = lut_settings_of(a.fast_luts, a.luts);
  c.altitude_offset_m = a.ground_altitude_m;
  c.sun_disc = a.sun_disc;
  c.sky_path = a.sky_path;
  c.fast_sky.sky_view_width = a.sky_view_width;
  c.fast_sky.sky_view_height = a.sky_view_height;
  c.fast_sky.froxels = {a.froxels[0], a.froxels[1], a.froxels[2]};
  c.skip_hidden_sky = a.sky_skipping;
  c.split_lighting = a.split_lighting;
  c.frustum_culling = o.checks.frustum_culling;
  c.gbuffer_material_variants = o.checks.gbuffer_material_variants;
  c.transparency.technique = o.transparency;
  c.transparency.knobs = knobs;
  c.shadows.enabled = sh.enabled;
  c.shadows.cascades = sh.cascades;
  c.shadows.resolution = sh.resolution;
  c.shadows.filter = sh.filter;
  c.shadows.max_distance_m = float(sh.max_distance_m);
  c.shadows.split_lambda = float(sh.split_lambda);
  c.shadows.normal_offset_texels = float(sh.normal_offset_texels);
  c.shadows.depth_bias_texels = float(sh.depth_bias_texels);
  c.shadows.pcf_radius_texels = float(sh.pcf_radius_texels);
  c.shadows.pcss_max_radius_texels = float(sh.pcss_max_radius_texels);
  return c;
}

renderer::FrameInputs inputs_of(const FrameRequest& r, const EngineOptions& o, const scene::SceneFile* file) {
  renderer::FrameInputs s;
  const bool atmosphere = o.atmosphere.enabled;
  s.time_each_pass = r.time_each_pass;

  // The sun: the request's direction or time, else the scene file's, else a
  // mid-morning default.
  if (r.sun_direction && r.solar_time) invalid("FrameRequest: give sun_direction or solar_time, not both");
  if (r.sun_direction) {
    const Vec3& d = *r.sun_direction;
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!std::isfinite(len) || len < 1e-9)
      invalid("FrameRequest.sun_direction must be a non-zero finite vector, not " + str(d));
    s.sun_direction = glm::vec3(float(d[0] / len), float(d[1] / len), float(d[2] / len));
  } else if (r.solar_time) {
    const Vec3 d = solar(*r.solar_time, "FrameRequest.solar_time").direction;
    s.sun_direction = glm::vec3(float(d[0]), float(d[1]), float(d[2]));
  } else if (file && (file->sun.direction || file->sun.has_date_time())) {
    s.sun_direction = sun_of_scene(file->sun);
  } else {
    s.sun_direction = sun::sun_direction(35.0, 200.0);
  }

  // The scene file's named atmosphere overrides, then visibility on top of them.
  if (atmosphere && file && !file->atmosphere.empty()) {
    try {
      s.atmosphere = atmosphere::apply_overrides(s.atmosphere, file->atmosphere);
    } catch (const std::invalid_argument& e) {
      invalid(std::string("scene file atmosphere: ") + e.what());
    }
  }
  // Visibility (atmosphere only): request, scene file, options.
  double visibility_km = o.atmosphere.visibility_km;
  if (file && file->visibility_m) visibility_km = *file->visibility_m / 1000.0;
  if (r.visibility_km) {
    if (!(std::isfinite(*r.visibility_km) && *r.visibility_km > 0.0))
      invalid("FrameRequest.visibility_km must be > 0 km, not " + std::to_string(*r.visibility_km));
    visibility_km = *r.visibility_km;
  }
  if (atmosphere && visibility_km > 0.0) s.atmosphere = atmosphere::with_visibility_km(s.atmosphere, visibility_km);

  // Exposure: request, scene file, then auto (atmosphere) or x1 (plain).
  std::optional<ExposureMode> mode = r.exposure.mode;
  double value = r.exposure.value;
  if (!mode && file && (file->exposure_auto || file->exposure_ev100)) {
    mode = file->exposure_auto ? ExposureMode::Auto : ExposureMode::Ev100;
    if (file->exposure_ev100) value = *file->exposure_ev100;
  }
  if (!mode) mode = atmosphere ? ExposureMode::Auto : ExposureMode::Multiplier;
  if (!std::isfinite(value) || (*mode == ExposureMode::Multiplier && value <= 0.0))
    invalid("FrameRequest.exposure.value must be finite (and > 0 as a multiplier), not " + std::to_string(value));
  if (!std::isfinite(r.exposure.compensation_ev)) invalid("FrameRequest.exposure.compensation_ev must be finite");
  s.exposure_mode = *mode;
  s.exposure = float(value);
  s.exposure_compensation_ev = float(r.exposure.compensation_ev);
  return s;
}

renderer::FrameSettings settings_of(const FrameRequest& r, const EngineOptions& o, const scene::SceneFile* file) {
  return renderer::FrameSettings(config_of(o), inputs_of(r, o, file));
}

}  // namespace skyglass::api

namespace skyglass {

Vec3 sun_direction(double elevation_deg, double azimuth_deg) {
  const glm::vec3 d = sun::sun_direction(elevation_deg, azimuth_deg);
  return Vec3{d.x, d.y, d.z};
}

SunPosition sun_position(const SolarTime& t) {
  return api::solar(t, "SolarTime");
}

CameraPose CameraPose::look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  using api::invalid, api::finite, api::to_glm, api::str;
  if (!finite(eye) || !finite(target) || !finite(up)) invalid("CameraPose::look_at: eye, target and up must be finite");
  const glm::dvec3 forward = to_glm(target) - to_glm(eye);
  if (glm::length(forward) < 1e-9)
    invalid("CameraPose::look_at: eye and target are both " + str(eye) + "; they must differ");
  const glm::dvec3 f = glm::normalize(forward);
  const glm::dvec3 side = glm::cross(f, to_glm(up));
  if (glm::length(side) < 1e-9 * std::max(1.0, glm::length(to_glm(up))))
    invalid("CameraPose::look_at: up " + str(up) + " is parallel to the view direction; give another up vector");
  const glm::dmat4 world = glm::inverse(glm::lookAt(to_glm(eye), to_glm(target), to_glm(up)));
  const glm::dquat q = glm::quat_cast(glm::dmat3(world));
  return CameraPose{eye, Quat{q.w, q.x, q.y, q.z}};
}

}  // namespace skyglass
