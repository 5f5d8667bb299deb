#include "samples/viewer/viewer.hpp"

#include "engine/core/context.hpp"
#include "engine/core/timing.hpp"
#include "engine/io/exr.hpp"
#include "engine/io/png.hpp"
#include "samples/viewer/fly_camera.hpp"
#include "samples/viewer/frame_log.hpp"
#include "samples/viewer/glfw_window.hpp"
#include "samples/viewer/swapchain_presenter.hpp"
#include "samples/viewer/viewer_scene.hpp"
#include "samples/viewer/window_input.hpp"
#include "skyglass/engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace skyglass::viewer {
namespace {

namespace fs = std::filesystem;

fs::path frame_path(const std::string& dir, uint32_t frame, const char* extension) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04u.%s", frame, extension);
  return fs::path(dir) / name;
}

void write_exr(const fs::path& path, const Frame& f) {
  std::map<std::string, std::string> attributes = {{"skyglassRadianceUnits", f.radiance_units}};
  if (!f.wavelengths_nm.empty()) attributes["skyglassWavelengthsNm"] = f.wavelengths_nm;
  io::write_exr(path, f.width, f.height, f.rgba32f, f.distance_m, attributes);
}

// Everything a run shares, headless or windowed.
struct Session {
  const ViewerOptions& options;
  Engine& engine;
  ViewerScene scene;
  size_t view = 0;
  FlyCamera camera;
  SunControl sun;
  bool sun_known = false;  // false until the first frame says which sun the scene has
  bool time_each_pass = false;
  std::optional<TimingCsv> csv;

  void select_view(size_t index) {
    view = index % scene.views.size();
    camera.set(scene.views[view]);
  }
  std::string title(const std::string& readout_line) const {
    return "Skyglass " + options.technique + " | view '" + scene.views[view].name + "' | " + readout_line;
  }
  // The frame of the current camera and sun; the first frame leaves the sun to
  // the Engine (the scene file's, else its default) and the keys move it from there.
  Frame render() {
    const SceneView v = camera.view();
    FrameRequest r;
    r.pose = v.pose;
    r.vertical_fov_rad = v.vertical_fov_rad;
    r.near_m = v.near_m;
    r.far_m = v.far_m;
    if (sun_known) r.sun_direction = sun.direction();
    r.outputs = Outputs{.linear_rgba32f = options.exr, .distance = options.exr, .tonemapped_rgba8 = true};
    r.time_each_pass = time_each_pass;
    Frame f = engine.render(r);
    if (!sun_known) sun.set(f.stats.sun_direction);
    sun_known = true;
    return f;
  }
};

int run_headless(Session& s) {
  for (uint32_t i = 0; i < s.options.frames; ++i) {
    const Frame f = s.render();
    io::write_png(frame_path(s.options.out, i, "png"), f.width, f.height, f.rgba8);
    if (s.options.exr) write_exr(frame_path(s.options.out, i, "exr"), f);
    s.csv->add(i, f.stats);
    std::cout << "frame " << i << ": " << readout(f.stats) << "\n";
  }
  return 0;
}

int run_windowed(Session& s, std::shared_ptr<core::ValidationMessenger>& validation) {
  const ViewerOptions& o = s.options;
  GlfwWindow window(o.width, o.height, s.title("starting"));
  // The window gets its own Vulkan device to present on: the Engine renders to
  // host memory, and the presenter uploads each frame (its cost is reported).
  core::ContextOptions present_options = core::ContextOptions::from_environment();
  present_options.fatal_validation = present_options.validation;
  present_options.instance_extensions = window.instance_extensions();
  present_options.device_extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  core::Context ctx(present_options);
  validation = ctx.shared_validation();
  const bool capture = !o.out.empty();
  SwapchainPresenter presenter(ctx, window, capture);
  WindowInput input(window.handle());

  double speed = 0.2 * s.scene.scale_m;  // metres per second: crosses the scene in ~5 s
  double last = window.time(), last_readout = last;
  std::vector<uint8_t> presented;
  for (uint32_t frame = 0; !window.should_close() && (o.frames == 0 || frame < o.frames);) {
    window.poll_events();
    const double now = window.time();
    const double dt = std::min(now - last, 0.25);  // a slow frame must not fling the camera
    last = now;
    const InputEvents e = input.take();
    if (e.view_number && size_t(*e.view_number) < s.scene.views.size()) s.select_view(size_t(*e.view_number));
    if (e.view_step != 0)
      s.select_view(size_t((long(s.view) + e.view_step) % long(s.scene.views.size()) + long(s.scene.views.size())));
    if (e.toggle_pass_times) {
      s.time_each_pass = !s.time_each_pass;
      std::cout << "per-pass times " << (s.time_each_pass ? "on" : "off") << "\n";
    }
    if (e.view_number || e.view_step) std::cout << "view '" << s.scene.views[s.view].name << "'\n";
    speed *= std::pow(1.25, e.scroll);
    s.camera.look(e.look_dx, e.look_dy);
    const HeldKeys held = input.held();
    s.camera.move(held.move, dt, speed * (held.fast ? 4.0 : 1.0));
    s.sun.move(45.0 * held.sun_azimuth, 20.0 * held.sun_elevation, dt);

    if (!presenter.ensure_current()) {  // minimized: nothing to draw into
      window.wait_events(0.1);
      continue;
    }
    const VkExtent2D extent = presenter.extent();
    if (extent.width != s.engine.options().width || extent.height != s.engine.options().height) {
      EngineOptions resized = s.engine.options();
      resized.width = extent.width;
      resized.height = extent.height;
      s.engine.set_options(resized);
    }
    const Frame f = s.render();
    const core::WallClock present_clock;
    if (!presenter.present(f.rgba8, capture ? &presented : nullptr)) continue;  // resized meanwhile
    const double present_ms = present_clock.elapsed_ms();

    if (capture) {
      io::write_png(frame_path(o.out, frame, "png"), f.width, f.height, presented);
      if (o.exr) write_exr(frame_path(o.out, frame, "exr"), f);
      s.csv->add(frame, f.stats, present_ms);
    }
    const std::string line = readout(f.stats);
    // Every frame of a short run; about once a second when interactive.
    if (o.frames > 0 || now - last_readout >= 1.0) {
      char sun[64];
      std::snprintf(sun, sizeof sun, "sun %.0f/%.0f deg", s.sun.elevation_deg(), s.sun.azimuth_deg());
      std::cout << "frame " << frame << " " << f.width << "x" << f.height << " " << sun << ": " << line << " | present "
                << present_ms << " ms" << std::endl;  // flushed: the console may be a pipe
      window.set_title(s.title(line));
      last_readout = now;
    }
    if (frame == 0 && o.resize_width > 0) window.resize(o.resize_width, o.resize_height);
    ++frame;
  }
  return 0;
}

}  // namespace

int run_viewer(const ViewerOptions& o) {
  // The technique first: an unknown one fails before any window or device exists.
  EngineOptions options = viewer_engine_options(o.technique, o.atmosphere, o.fast_luts, o.width, o.height);
  // With validation on (SKYGLASS_VALIDATION=1), the first message fails the frame that caused it.
  Engine engine(options);
  engine.load_scene(o.scene);
  Session s{o, engine, viewer_scene(engine)};
  s.time_each_pass = o.pass_times;
  s.select_view(find_view(s.scene, o.view));
  if (!o.out.empty()) {
    fs::create_directories(o.out);
    s.csv.emplace(fs::path(o.out) / "timings.csv");
  }
  // The presenter's messenger outlives its context, so the messages of its
  // teardown (leaked objects) count too.
  std::shared_ptr<core::ValidationMessenger> validation;
  const int code = o.headless() ? run_headless(s) : run_windowed(s, validation);
  const uint32_t messages = validation ? validation->error_count() + validation->warning_count() : 0;
  if (messages > 0) {
    std::cerr << "skyglass-sample: " << messages << " validation message(s), see above\n";
    return 3;
  }
  return code;
}

}  // namespace skyglass::viewer
