// skyglass: command-line front end over the public skyglass::Engine. Renders a
// glTF or scene file to EXR (+ PNG), dumps the compiled frame graph as
// Graphviz, counts what a view sees; `sky` and `luts` run the atmosphere
// tables alone. Every failure ends with one message and a non-zero exit;
// outputs are written atomically.
#include "engine/api/frame_request.hpp"
#include "engine/io/atomic_write.hpp"
#include "engine/io/exr.hpp"
#include "engine/io/io_error.hpp"
#include "engine/io/png.hpp"
#include "passes/atmosphere/lut_cache.hpp"
#include "skyglass/engine.hpp"
#include "tools/cli/cli_options.hpp"
#include "tools/cli/engine_request.hpp"
#include "tools/cli/luts_command.hpp"
#include "tools/cli/sky_command.hpp"
#include "tools/cli/timing_report.hpp"

#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>

namespace {

using namespace skyglass;

int print_stats(Engine& engine, const cli::Options& o) {
  const SceneView view = cli::pick_view(engine.views(), o);
  const VisibleCounts c = engine.visible_counts(cli::frame_request(o, view));
  std::cout << "scene " << o.scene << ", view '" << view.name << "', " << o.width << "x" << o.height
            << " (frustum culling, no occlusion culling)\n"
            << "  visible objects        " << c.objects << " of " << c.objects_total << "\n"
            << "  visible draws          " << c.draws << " of " << c.draws_total << "\n"
            << "  visible triangles      " << c.triangles << "\n"
            << "  visible vertices       " << c.vertices << "\n"
            << "  transparent draws      " << c.blend_draws << " (" << c.blend_triangles << " triangles)\n";
  if (c.blend_draws == 0) {
    std::cout << "  transparent fragments  0\n";
    return 0;
  }
  // Fragments are counted by rendering the view once with the linked list
  // (plain lighting: the count does not depend on it).
  EngineOptions counting = engine.options();
  counting.transparency = Transparency::LinkedList;
  counting.atmosphere.enabled = false;
  engine.set_options(counting);
  FrameRequest r = cli::frame_request(o, view);
  r.outputs = Outputs{.linear_rgba32f = false};
  const FrameStats s = engine.render(r).stats;
  std::cout << "  transparent fragments  " << s.transparent_fragments << " (" << s.transparent_fragments_lost
            << " lost, measured by the linked-list insert pass)\n";
  return 0;
}

// The technique names its own figures (TransparencyNode::summary()).
void print_transparency(const FrameStats& s) {
  std::cerr << "skyglass: transparency " << s.transparency;
  if (!s.transparency_summary.empty()) std::cerr << ": " << s.transparency_summary;
  std::cerr << "\n";
}

// The tables' atmosphere and settings as the Engine would use them.
struct AtmosphereTables {
  atmosphere::AtmosphereParameters params;
  atmosphere::LutSettings luts;
};
AtmosphereTables atmosphere_tables(const cli::Options& o) {
  const EngineOptions options = cli::engine_options(o);
  FrameRequest r;
  r.visibility_km = o.visibility_km;
  return {api::inputs_of(r, options, nullptr).atmosphere, api::config_of(options).luts};
}

int run(const cli::Options& o) {
  if (o.command == "sky") {
    const AtmosphereTables t = atmosphere_tables(o);
    return cli::run_sky_command(o.sky_in, o.sky_out, t.params, t.luts,
                                passes::atmosphere::lut_cache_options(o.lut_cache));
  }
  if (o.command == "luts") {
    const AtmosphereTables t = atmosphere_tables(o);
    return cli::run_luts_command(o.luts_out, t.params, t.luts, passes::atmosphere::lut_cache_options(o.lut_cache));
  }
  Engine engine(cli::engine_options(o));
  engine.load_scene(o.scene);
  if (o.command == "stats") return print_stats(engine, o);
  const SceneView view = cli::pick_view(engine.views(), o);
  FrameRequest request = cli::frame_request(o, view);
  if (request.solar_time) {
    const SunPosition sun = sun_position(*request.solar_time);
    std::cerr << "skyglass: sun at elevation " << sun.elevation_deg << " deg, azimuth " << sun.azimuth_deg << " deg\n";
  }

  if (o.command == "graph") {
    const std::string dot = engine.graph_dot(request);
    io::write_file_atomic(o.out_dot, [&](const std::filesystem::path& tmp) {
      std::ofstream f(tmp, std::ios::binary);
      f << dot;
      if (!f) throw io::IoError("cannot write " + tmp.string());
    });
    std::cerr << "skyglass: wrote " << o.out_dot << "\n";
    return 0;
  }

  Frame frame = engine.render(request);
  if (!frame.stats.lut_tables_from_cache.empty() || !frame.stats.lut_tables_stored.empty()) {
    const auto list = [](const std::vector<std::string>& names) {
      std::string text;
      for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
      return text.empty() ? std::string("none") : text;
    };
    std::cerr << "skyglass: atmosphere tables: from the LUT cache " << list(frame.stats.lut_tables_from_cache)
              << "; computed and cached " << list(frame.stats.lut_tables_stored) << "\n";
  }
  if (o.timings) {
    // The first frame pays for shader JIT, allocation and the atmosphere
    // precompute (its cached LUT passes run only then): report it on its own.
    cli::TimingReport first;
    first.add(frame.stats);
    std::cout << "first frame (shader JIT, allocation, LUT precompute):\n" << first.format(o.width, o.height);
    cli::TimingReport report;
    FrameRequest moving = request;
    for (uint32_t i = 0; i < o.frames; ++i) {
      if (o.camera_step)  // a rigid move: the camera keeps its orientation
        for (size_t axis = 0; axis < 3; ++axis) moving.pose.position[axis] += (*o.camera_step)[axis];
      frame = engine.render(moving);
      report.add(frame.stats);
    }
    std::cout << report.format(o.width, o.height);
    std::cout << "  opaque draws: " << frame.stats.opaque_draws_drawn << " of " << frame.stats.opaque_draws
              << " inside the view frustum\n";
  }
  if (frame.stats.has_transparency) print_transparency(frame.stats);
  std::map<std::string, std::string> attributes = {
      {"skyglassRadianceUnits", frame.radiance_units},
      {"skyglassZ", "Euclidean distance from the camera centre in metres, +inf for sky"}};
  if (!frame.wavelengths_nm.empty()) attributes["skyglassWavelengthsNm"] = frame.wavelengths_nm;
  io::write_exr(o.out_exr, frame.width, frame.height, frame.rgba32f, frame.distance_m, attributes);
  std::cerr << "skyglass: wrote " << o.out_exr << "\n";
  if (!o.out_png.empty()) {
    io::write_png(o.out_png, frame.width, frame.height, frame.rgba8);
    std::cerr << "skyglass: wrote " << o.out_png << "\n";
  }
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
