// skyglass: command-line front end. Renders a glTF scene to EXR (+ PNG), or
// dumps the compiled frame graph as Graphviz. Every failure ends with one
// message and a non-zero exit; outputs are written atomically.
#include "engine/core/context.hpp"
#include "engine/io/atomic_write.hpp"
#include "engine/io/exr.hpp"
#include "engine/io/io_error.hpp"
#include "engine/io/png.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "tools/cli/cli_options.hpp"
#include "tools/cli/timing_report.hpp"

#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>

namespace {

using namespace skyglass;

scene::ViewSetup pick_view(const scene::Scene& s, const cli::Options& o) {
  const float aspect = float(o.width) / float(o.height);
  if (o.camera) {
    if (*o.camera >= s.cameras.size())
      throw std::runtime_error("--camera " + std::to_string(*o.camera) + ": the scene has " +
                               std::to_string(s.cameras.size()) + " camera(s)");
    return scene::camera_view(s.cameras[*o.camera], aspect);
  }
  if (!s.cameras.empty()) return scene::camera_view(s.cameras[0], aspect);
  return scene::camera_view(scene::frame_bounds(s.bounds, 0.8f, aspect), aspect);
}

int run(const cli::Options& o) {
  // Load before touching Vulkan: a bad file fails fast with the loader's message.
  const scene::Scene s = scene::load_gltf(o.scene);
  core::Context ctx(core::ContextOptions::from_environment());
  renderer::Renderer r(ctx);
  r.load_scene(s);
  renderer::FrameSettings settings;
  settings.width = o.width;
  settings.height = o.height;
  settings.exposure = o.exposure;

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

  const scene::ViewSetup view = pick_view(s, o);
  settings.time_each_pass = o.timings;
  renderer::Frame frame = r.render(view, settings);
  if (o.timings) {
    // The first frame pays for shader JIT and allocation; report the timed ones.
    cli::TimingReport report;
    for (uint32_t i = 0; i < o.frames; ++i) {
      frame = r.render(view, settings);
      report.add(frame.stats);
    }
    std::cout << report.format(o.width, o.height);
  }
  io::write_exr(o.out_exr, frame.width, frame.height, frame.radiance, frame.distance);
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
