// skyglass: command-line front end. Renders a glTF scene to EXR (+ PNG), or
// dumps the compiled frame graph as Graphviz. Every failure ends with one
// message and a non-zero exit; outputs are written atomically.
#include "engine/atmosphere/atmosphere_overrides.hpp"
#include "engine/core/context.hpp"
#include "engine/io/atomic_write.hpp"
#include "engine/io/exr.hpp"
#include "engine/io/io_error.hpp"
#include "engine/io/png.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/scene_file.hpp"
#include "engine/scene/visibility.hpp"
#include "engine/sun/solar_position.hpp"
#include "tools/cli/cli_options.hpp"
#include "tools/cli/lut_knobs.hpp"
#include "tools/cli/luts_command.hpp"
#include "tools/cli/sky_command.hpp"
#include "tools/cli/timing_report.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>

namespace {

using namespace skyglass;

scene::ViewSetup pick_view(const scene::Scene& s, const cli::Options& o) {
  const float aspect = float(o.width) / float(o.height);
  if (o.eye) {
    const glm::vec3 eye((*o.eye)[0], (*o.eye)[1], (*o.eye)[2]);
    const glm::vec3 target((*o.look_at)[0], (*o.look_at)[1], (*o.look_at)[2]);
    if (glm::length(target - eye) < 1e-6f) throw std::runtime_error("--eye and --look-at must differ");
    const glm::vec3 forward = glm::normalize(target - eye);
    const glm::vec3 up = std::abs(forward.y) > 0.999f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    scene::Camera cam;
    cam.world = glm::inverse(glm::lookAt(eye, target, up));
    cam.yfov = glm::radians(o.fov_deg);
    cam.znear = 0.05f;
    cam.zfar = 0.0f;  // infinite: outdoor views reach the horizon
    return scene::camera_view(cam, aspect);
  }
  if (o.camera) {
    if (*o.camera >= s.cameras.size())
      throw std::runtime_error("--camera " + std::to_string(*o.camera) + ": the scene has " +
                               std::to_string(s.cameras.size()) + " camera(s)");
    return scene::camera_view(s.cameras[*o.camera], aspect);
  }
  if (!s.cameras.empty()) return scene::camera_view(s.cameras[0], aspect);
  return scene::camera_view(scene::frame_bounds(s.bounds, 0.8f, aspect), aspect);
}

bool is_scene_file(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

// A glTF file is loaded as a scene file with one object per draw and no views.
scene::SceneFile load(const cli::Options& o) {
  if (is_scene_file(o.scene)) return scene::load_scene_file(o.scene);
  scene::SceneFile f;
  f.source = o.scene;
  f.scene = scene::load_gltf(o.scene);
  f.objects = scene::objects_of(f.scene);
  return f;
}

// A scene file's named view (--view, default its first) unless --eye overrides it.
scene::ViewSetup pick_view(const scene::SceneFile& f, const cli::Options& o) {
  if (f.views.empty() || o.eye) return pick_view(f.scene, o);
  const scene::NamedView& v = o.view.empty() ? f.views.front() : f.view(o.view);
  return scene::camera_view(v.camera, float(o.width) / float(o.height));
}

// Sun, exposure and visibility from a scene file, where the command line gives none.
void apply_scene_file(const scene::SceneFile& f, const cli::Options& o, renderer::FrameSettings& s) {
  if (o.time_iso.empty() && !o.sun_elevation_deg) {
    if (f.sun.direction) {
      s.sun_direction = *f.sun.direction;
    } else if (f.sun.has_date_time()) {
      s.sun_direction = sun::sun_direction_at_local_time(f.sun.date, f.sun.time, f.sun.utc_offset_hours,
                                                         sun::Observer{f.sun.latitude_deg, f.sun.longitude_deg});
    }
  }
  if (!o.exposure_ev100 && !o.auto_exposure) {
    if (f.exposure_auto) {
      s.exposure_mode = skyglass::ExposureMode::Auto;
    } else if (f.exposure_ev100) {
      s.exposure_mode = skyglass::ExposureMode::Ev100;
      s.exposure = static_cast<float>(*f.exposure_ev100);
    }
  }
  if (!f.atmosphere.empty()) s.atmosphere = atmosphere::apply_overrides(s.atmosphere, f.atmosphere);
  if (!o.visibility_km && f.visibility_m) s.atmosphere = atmosphere::with_visibility_km(s.atmosphere, *f.visibility_m / 1000.0);
}

int print_stats(const scene::SceneFile& f, const cli::Options& o) {
  const scene::ViewSetup view = pick_view(f, o);
  const scene::ViewCounts c = scene::count_visible(f.scene, f.objects, view);
  const std::string name = !o.view.empty() ? o.view : f.views.empty() ? "(default camera)" : f.views.front().name;
  std::cout << "scene " << f.source << ", view '" << name << "', " << o.width << "x" << o.height
            << " (frustum culling, no occlusion culling)\n"
            << "  visible objects        " << c.objects << " of " << f.objects.size() << "\n"
            << "  visible draws          " << c.draws << " of " << f.scene.draws.size() << "\n"
            << "  visible triangles      " << c.triangles << "\n"
            << "  visible vertices       " << c.vertices << "\n"
            << "  transparent draws      " << c.blend_draws << " (" << c.blend_triangles << " triangles)\n";
  if (c.blend_draws == 0) {
    std::cout << "  transparent fragments  0\n";
    return 0;
  }
  // Fragments are counted by rendering the view once with the linked list
  // (plain lighting: the count does not depend on it).
  core::Context ctx(core::ContextOptions::from_environment());
  renderer::Renderer r(ctx);
  r.load_scene(f.scene);
  renderer::FrameSettings settings;
  settings.width = o.width;
  settings.height = o.height;
  const renderer::Frame frame = r.render(view, settings);
  std::cout << "  transparent fragments  " << frame.transparency.fragments << " (" << frame.transparency.lost
            << " lost, measured by the linked-list insert pass)\n";
  return 0;
}

// Lighting, sun and exposure from the command line.
renderer::FrameSettings frame_settings(const cli::Options& o) {
  renderer::FrameSettings s;
  s.width = o.width;
  s.height = o.height;
  s.lighting = o.atmosphere ? renderer::LightingMode::Atmosphere : renderer::LightingMode::Plain;
  s.frustum_culling = o.frustum_culling;
  s.gbuffer_material_variants = o.gbuffer_variants;
  if (o.auto_exposure || (o.atmosphere && !o.exposure_ev100)) {
    s.exposure_mode = skyglass::ExposureMode::Auto;
  } else if (o.exposure_ev100) {
    s.exposure_mode = skyglass::ExposureMode::Ev100;
    s.exposure = *o.exposure_ev100;
  }
  if (!o.time_iso.empty()) {
    const sun::SolarPosition p =
        sun::solar_position(sun::parse_iso8601(o.time_iso), sun::Observer{*o.latitude_deg, *o.longitude_deg});
    s.sun_direction = sun::sun_direction(p.apparent_elevation_deg, p.azimuth_deg);
    std::cerr << "skyglass: sun at elevation " << p.apparent_elevation_deg << " deg, azimuth " << p.azimuth_deg
              << " deg\n";
  } else if (o.sun_elevation_deg) {
    s.sun_direction = sun::sun_direction(*o.sun_elevation_deg, o.sun_azimuth_deg);
  } else if (o.atmosphere) {
    s.sun_direction = sun::sun_direction(35.0, 200.0);  // a mid-morning default
  }
  if (o.visibility_km) s.atmosphere = atmosphere::with_visibility_km(s.atmosphere, *o.visibility_km);
  s.altitude_offset_m = o.altitude_offset_m;
  s.luts = cli::apply_lut_knobs(o, s.luts);
  s.transparency.technique = *passes::parse_technique(o.transparency);
  s.transparency.list_depth = o.list_depth;
  s.transparency.inferred_lighting_scale = o.inferred_lighting_scale;
  s.sky_path = o.sky_path == "fast" ? skyglass::SkyPath::Fast : skyglass::SkyPath::Full;
  if (o.sky_view_size) {
    s.fast_sky.sky_view_width = (*o.sky_view_size)[0];
    s.fast_sky.sky_view_height = (*o.sky_view_size)[1];
  }
  s.skip_hidden_sky = o.sky_skipping;
  s.split_lighting = o.split_lighting;
  if (o.froxels) s.fast_sky.froxels = {(*o.froxels)[0], (*o.froxels)[1], (*o.froxels)[2]};
  return s;
}

int run(const cli::Options& o) {
  if (o.command == "sky") {
    const renderer::FrameSettings s = frame_settings(o);
    return cli::run_sky_command(o.sky_in, o.sky_out, s.atmosphere, s.luts, passes::atmosphere::lut_cache_options(o.lut_cache));
  }
  if (o.command == "luts") {
    const renderer::FrameSettings s = frame_settings(o);
    return cli::run_luts_command(o.luts_out, s.atmosphere, s.luts, passes::atmosphere::lut_cache_options(o.lut_cache));
  }
  // Load before touching Vulkan: a bad file fails fast with the loader's message.
  const scene::SceneFile file = load(o);
  const scene::Scene& s = file.scene;
  if (o.command == "stats") return print_stats(file, o);
  core::Context ctx(core::ContextOptions::from_environment());
  renderer::Renderer r(ctx);
  r.set_lut_cache(passes::atmosphere::lut_cache_options(o.lut_cache));
  r.load_scene(s, {.max_anisotropy = o.anisotropy});
  renderer::FrameSettings settings = frame_settings(o);
  apply_scene_file(file, o, settings);

  if (o.command == "graph") {
    const std::string dot = r.graph_dot(settings);
    io::write_file_atomic(o.out_dot, [&](const std::filesystem::path& tmp) {
      std::ofstream f(tmp, std::ios::binary);
      f << dot;
      if (!f) throw io::IoError("cannot write " + tmp.string());
    });
    std::cerr << "skyglass: wrote " << o.out_dot << "\n";
    return 0;
  }

  const scene::ViewSetup view = pick_view(file, o);
  settings.time_each_pass = o.timings;
  renderer::Frame frame = r.render(view, settings);
  if (!frame.lut_stages_restored.empty() || !frame.lut_stages_stored.empty()) {
    const auto list = [](const std::vector<std::string>& names) {
      std::string text;
      for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
      return text.empty() ? std::string("none") : text;
    };
    std::cerr << "skyglass: atmosphere tables: from the LUT cache " << list(frame.lut_stages_restored)
              << "; computed and cached " << list(frame.lut_stages_stored) << "\n";
  }
  if (o.timings) {
    // The first frame pays for shader JIT, allocation and the atmosphere
    // precompute (its cached LUT passes run only then): report it on its own.
    cli::TimingReport first;
    first.add(frame.stats);
    std::cout << "first frame (shader JIT, allocation, LUT precompute):\n" << first.format(o.width, o.height);
    cli::TimingReport report;
    scene::ViewSetup moving = view;
    for (uint32_t i = 0; i < o.frames; ++i) {
      if (o.camera_step) {
        // A rigid move: the view matrix follows the position.
        const glm::vec3 step((*o.camera_step)[0], (*o.camera_step)[1], (*o.camera_step)[2]);
        moving.position += step;
        moving.view = moving.view * glm::translate(glm::mat4(1.0f), -step);
      }
      frame = r.render(moving, settings);
      report.add(frame.stats);
    }
    std::cout << report.format(o.width, o.height);
    std::cout << "  opaque draws: " << frame.opaque_draws_drawn << " of " << frame.opaque_draws
              << " inside the view frustum\n";
  }
  if (frame.has_transparency) {
    const passes::TransparencyStats& t = frame.transparency;
    std::cerr << "skyglass: transparency " << t.technique;
    if (t.capacity_nodes > 0)
      std::cerr << ": " << t.fragments << " fragments, " << t.lost << " lost, " << t.merged << " merged beyond K, pool "
                << t.capacity_nodes << " nodes (" << double(t.pool_bytes) / (1024.0 * 1024.0) << " MiB, "
                << int(t.occupancy * 100.0 + 0.5) << " % used), " << t.renders << " render(s)";
    else if (t.technique == "inferred")
      std::cerr << ": " << t.fragments << " fragments, " << t.lost << " lost (stipple slot taken by a nearer layer), "
                << t.borrowed << " lit from the wider DSF window, "
                << double(t.memory_bytes) / (1024.0 * 1024.0) << " MiB";
    std::cerr << "\n";
  }
  std::map<std::string, std::string> attributes = {
      {"skyglassRadianceUnits", frame.radiance_units},
      {"skyglassZ", "Euclidean distance from the camera centre in metres, +inf for sky"}};
  if (!frame.wavelengths_nm.empty()) attributes["skyglassWavelengthsNm"] = frame.wavelengths_nm;
  io::write_exr(o.out_exr, frame.width, frame.height, frame.radiance, frame.distance, attributes);
  std::cerr << "skyglass: wrote " << o.out_exr << "\n";
  if (!o.out_png.empty()) {
    io::write_png(o.out_png, frame.width, frame.height, frame.ldr);
    std::cerr << "skyglass: wrote " << o.out_png << "\n";
  }
  ctx.save_pipeline_cache();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  cli::Options options;
  try {
    options = cli::parse_options(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const cli::UsageError& e) {
    std::cerr << "skyglass: " << e.what() << "\n" << cli::usage();
    return 2;
  }
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::cerr << "skyglass: error: " << e.what() << "\n";
    return 1;
  }
}
