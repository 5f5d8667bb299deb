#include "samples/viewer/viewer.hpp"

#include "engine/core/context.hpp"
#include "engine/core/timing.hpp"
#include "engine/io/exr.hpp"
#include "engine/io/png.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/scene/view.hpp"
#include "samples/viewer/fly_camera.hpp"
#include "samples/viewer/frame_log.hpp"
#include "samples/viewer/glfw_window.hpp"
#include "samples/viewer/swapchain_presenter.hpp"
#include "samples/viewer/viewer_scene.hpp"
#include "samples/viewer/window_input.hpp"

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

void write_exr(const fs::path& path, const renderer::Frame& f) {
  std::map<std::string, std::string> attributes = {{"skyglassRadianceUnits", f.radiance_units}};
  if (!f.wavelengths_nm.empty()) attributes["skyglassWavelengthsNm"] = f.wavelengths_nm;
  io::write_exr(path, f.width, f.height, f.radiance, f.distance, attributes);
}

scene::ViewSetup view_of(const FlyCamera& camera, const renderer::FrameSettings& s) {
  return scene::camera_view(camera.camera(), float(s.width) / float(s.height));
}

// Everything a run shares, headless or windowed.
struct Session {
  const ViewerOptions& options;
  ViewerScene scene;
  size_t view = 0;
  renderer::FrameSettings settings;
  FlyCamera camera;
  SunControl sun;
  std::optional<TimingCsv> csv;

  void select_view(size_t index) {
    view = index % scene.views.size();
    camera.set(scene.views[view].camera);
  }
  std::string title(const std::string& readout_line) const {
    return "Skyglass " + options.technique + " | view '" + scene.views[view].name + "' | " + readout_line;
  }
};

int run_headless(Session& s, core::Context& ctx) {
  renderer::Renderer r(ctx);
  r.set_lut_cache(passes::atmosphere::lut_cache_options());  // SKYGLASS_LUT_CACHE, docs/lut-cache.md
  r.load_scene(s.scene.file.scene);
  for (uint32_t i = 0; i < s.options.frames; ++i) {
    s.settings.sun_direction = s.sun.direction();
    const renderer::Frame f = r.render(view_of(s.camera, s.settings), s.settings);
    io::write_png(frame_path(s.options.out, i, "png"), f.width, f.height, f.ldr);
    if (s.options.exr) write_exr(frame_path(s.options.out, i, "exr"), f);
    s.csv->add(i, f.stats);
    std::cout << "frame " << i << ": " << readout(f.stats) << "\n";
  }
  return 0;
}

int run_windowed(Session& s, core::ContextOptions context_options,
                 std::shared_ptr<core::ValidationMessenger>& validation) {
  const ViewerOptions& o = s.options;
  GlfwWindow window(o.width, o.height, s.title("starting"));
  context_options.instance_extensions = window.instance_extensions();
  context_options.device_extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  core::Context ctx(context_options);
  validation = ctx.shared_validation();
  renderer::Renderer r(ctx);
  r.set_lut_cache(passes::atmosphere::lut_cache_options());  // SKYGLASS_LUT_CACHE, docs/lut-cache.md
  r.load_scene(s.scene.file.scene);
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
      s.settings.time_each_pass = !s.settings.time_each_pass;
      std::cout << "per-pass times " << (s.settings.time_each_pass ? "on" : "off") << "\n";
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
    s.settings.width = presenter.extent().width;
    s.settings.height = presenter.extent().height;
    s.settings.sun_direction = s.sun.direction();
    const renderer::Frame f = r.render(view_of(s.camera, s.settings), s.settings);
    const core::WallClock present_clock;
    if (!presenter.present(f.ldr, capture ? &presented : nullptr)) continue;  // resized meanwhile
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
  // Scene and technique first: a bad file or an unknown technique fails before
  // any window or device exists.
  Session s{o, load_viewer_scene(o.scene)};
  s.settings = base_settings(s.scene, o.technique, o.atmosphere, o.fast_luts, o.width, o.height);
  s.settings.time_each_pass = o.pass_times;
  s.sun.set(s.settings.sun_direction);
  s.select_view(find_view(s.scene, o.view));
  if (!o.out.empty()) {
    fs::create_directories(o.out);
    s.csv.emplace(fs::path(o.out) / "timings.csv");
  }

  core::ContextOptions context_options = core::ContextOptions::from_environment();
  // With validation on, the first message fails the frame that caused it.
  context_options.fatal_validation = context_options.validation;
  // The messenger outlives the context, so the messages of its teardown
  // (leaked objects) count too.
  std::shared_ptr<core::ValidationMessenger> validation;
  int code = 0;
  if (o.headless()) {
    core::Context ctx(context_options);
    validation = ctx.shared_validation();
    code = run_headless(s, ctx);
  } else {
    // The windowed run makes its own context: it needs the window's extensions.
    code = run_windowed(s, context_options, validation);
  }
  const uint32_t messages = validation ? validation->error_count() + validation->warning_count() : 0;
  if (messages > 0) {
    std::cerr << "skyglass-sample: " << messages << " validation message(s), see above\n";
    return 3;
  }
  return code;
}

}  // namespace skyglass::viewer
