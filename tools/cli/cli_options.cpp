#include "tools/cli/cli_options.hpp"

#include "passes/transparency/technique_registry.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace skyglass::cli {
namespace {

uint32_t parse_uint(const std::string& flag, const std::string& value, uint32_t min, uint32_t max) {
  uint32_t v = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || end != value.data() + value.size() || v < min || v > max)
    throw UsageError(flag + " expects an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                     "], got '" + value + "'");
  return v;
}

double parse_number(const std::string& flag, const std::string& value, double min, double max) {
  try {
    size_t used = 0;
    const double v = std::stod(value, &used);
    if (used != value.size() || !std::isfinite(v) || v < min || v > max) throw std::invalid_argument(value);
    return v;
  } catch (const std::exception&) {
    throw UsageError(flag + " expects a number in [" + std::to_string(min) + ", " + std::to_string(max) +
                     "], got '" + value + "'");
  }
}

std::array<float, 3> parse_vec3(const std::string& flag, const std::string& value) {
  std::array<float, 3> v{};
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t comma = value.find(',', start);
    if ((i < 2) != (comma != std::string::npos)) throw UsageError(flag + " expects X,Y,Z, got '" + value + "'");
    v[size_t(i)] = float(parse_number(flag, value.substr(start, comma - start), -1e9, 1e9));
    start = comma + 1;
  }
  return v;
}

// Comma-separated integers in [min, max], as many as `form` ("W,H") names.
std::vector<uint32_t> parse_uint_list(const std::string& flag, const std::string& value, const std::string& form,
                                      uint32_t min, uint32_t max) {
  const size_t count = size_t(std::count(form.begin(), form.end(), ',')) + 1;
  std::vector<uint32_t> v;
  size_t start = 0;
  for (size_t i = 0; i < count; ++i) {
    const size_t comma = value.find(',', start);
    if ((i + 1 < count) != (comma != std::string::npos))
      throw UsageError(flag + " expects " + form + ", got '" + value + "'");
    v.push_back(parse_uint(flag, value.substr(start, comma - start), min, max));
    start = comma + 1;
  }
  return v;
}

std::array<uint32_t, 4> parse_size4(const std::string& flag, const std::string& value) {
  const std::vector<uint32_t> v = parse_uint_list(flag, value, "R,MU,MU_S,NU", 2, 16384);
  return {v[0], v[1], v[2], v[3]};
}

// One line per registered transparency knob: its flag, what it does, its values.
std::string transparency_knob_usage() {
  std::string text = "  technique knobs (render, stats, graph; each read by the techniques in brackets):\n";
  for (const passes::RegisteredKnob& k : passes::registered_knobs()) {
    std::ostringstream line;
    line.precision(15);
    line << "             [--" << k.spec.name << " V] " << k.spec.help << " [";
    for (size_t i = 0; i < k.techniques.size(); ++i) line << (i ? ", " : "") << passes::technique_name(k.techniques[i]);
    line << "]: " << passes::knob_allowed_text(k.spec) << ", default " << k.spec.default_value << "\n";
    text += line.str();
  }
  return text;
}

// The registered knob whose flag is `flag` ("--list-depth"), or null.
std::optional<passes::KnobSpec> knob_of_flag(const std::string& flag) {
  if (flag.rfind("--", 0) != 0) return std::nullopt;
  for (const passes::RegisteredKnob& k : passes::registered_knobs())
    if (flag.compare(2, std::string::npos, k.spec.name) == 0) return k.spec;
  return std::nullopt;
}

}  // namespace

std::string usage() {
  return "usage:\n"
         "  skyglass render --scene PATH.gltf|.glb|.json [--view NAME] --width W --height H --out FILE.exr [--png "
         "FILE.png]\n"
         "                  [--camera N] [--exposure EV100|auto] [--timings [--frames N] [--camera-step DX,DY,DZ]]\n"
         "                  [--atmosphere on|off] [--frustum-culling on|off] [--gbuffer-variants on|off]\n"
         "                  [--anisotropy N (1..16, 1 = off; default the device's: its maximum up to 16, 1 on lavapipe "
         "22)]\n"
         "                  [--sun-elevation DEG --sun-azimuth DEG |\n"
         "                   --time ISO8601 --lat DEG --lon DEG] [--visibility-km X] [--altitude-offset M]\n"
         "                  [--eye X,Y,Z --look-at X,Y,Z [--fov DEG]] [--orders N] [--lut-fp32] [--wavelengths N]\n"
         "                  [--transparency " +
         passes::technique_names("|") +
         "] [technique knobs]\n"
         "                  [--sky-path full|fast [--sky-view-size W,H] [--froxels X,Y,Z] [--sky-skipping on|off]]\n"
         "                  [--lighting-draws split|single]\n"
         "                  [--shadows on|off [--shadow-cascades 1..4] [--shadow-resolution 256..8192]\n"
         "                   [--shadow-filter hard|pcf|pcss] [--shadow-distance M]]\n"
         "  skyglass graph  --scene PATH.gltf|.glb --dot FILE.dot [--width W --height H]\n"
         "  skyglass sky    --in QUERIES.csv --out RESULT.csv [LUT knobs] [--visibility-km X]\n"
         "  skyglass luts   --out DIR | --into-cache [LUT knobs] [--visibility-km X]   (EXR tables + per-step times)\n"
         "  skyglass stats  --scene PATH.gltf|.glb|.json [--view NAME] [--camera N] [--width W --height H]\n"
         "  LUT knobs: [--lut-preset default|fast] [--orders N | --adaptive EPS [--max-orders N]] [--lut-fp32]\n"
         "             [--scattering-size R,MU,MU_S,NU] [--density-size R,MU,MU_S,NU] [--density-directions N]\n"
         "             [--segments SINGLE,MULTIPLE] [--wavelengths 3|6|9|..|30 (bands of 3 over 400-700 nm)]\n" +
         transparency_knob_usage() +
         "  (--scene FILE.json reads a scene file; --view NAME picks one of its views, default the first)\n"
         "  render, graph, sky, luts: [--lut-cache DIR|off] keeps the atmosphere tables on disk across runs\n"
         "             (default $SKYGLASS_LUT_CACHE, else $XDG_CACHE_HOME/skyglass/luts; docs/lut-cache.md)\n"
         "environment: SKYGLASS_VALIDATION=1 (Khronos validation), SKYGLASS_DEVICE=<name substring>,\n"
         "             SKYGLASS_LUT_CACHE=DIR|off, SKYGLASS_LUT_CACHE_MAX_MIB=N (default 2048)\n";
}

Options parse_options(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("missing command (render, graph, stats, sky or luts)");
  Options o;
  o.command = args[0];
  if (o.command != "render" && o.command != "graph" && o.command != "stats" && o.command != "sky" &&
      o.command != "luts")
    throw UsageError("unknown command '" + o.command + "'");
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& flag = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(flag + " needs a value");
      return args[++i];
    };
    // Upper bounds keep a typo from asking for an image no device can hold.
    if (flag == "--scene") o.scene = value();
    else if (flag == "--width") o.width = parse_uint(flag, value(), 1, 16384);
    else if (flag == "--height") o.height = parse_uint(flag, value(), 1, 16384);
    else if (flag == "--out" && o.command == "render") o.out_exr = value();
    else if (flag == "--in" && o.command == "sky") o.sky_in = value();
    else if (flag == "--out" && o.command == "sky") o.sky_out = value();
    else if (flag == "--out" && o.command == "luts") o.luts_out = value();
    else if (flag == "--png" && o.command == "render") o.out_png = value();
    else if (flag == "--dot" && o.command == "graph") o.out_dot = value();
    else if (flag == "--lut-cache" && o.command != "stats") {
      o.lut_cache = value();
      if (o.lut_cache->empty()) throw UsageError("--lut-cache expects a directory or off, got ''");
    }
    else if (flag == "--into-cache" && o.command == "luts") o.into_cache = true;
    else if (flag == "--camera") o.camera = parse_uint(flag, value(), 0, 1u << 20);
    else if (flag == "--exposure") {
      const std::string& v = value();
      if (v == "auto") o.auto_exposure = true;
      else o.exposure_ev100 = float(parse_number(flag, v, -20.0, 30.0));
    }
    else if (flag == "--atmosphere") {
      const std::string& v = value();
      if (v != "on" && v != "off") throw UsageError("--atmosphere expects on or off, got '" + v + "'");
      o.atmosphere = v == "on";
    }
    else if (flag == "--frustum-culling") {
      const std::string& v = value();
      if (v != "on" && v != "off") throw UsageError("--frustum-culling expects on or off, got '" + v + "'");
      o.frustum_culling = v == "on";
    }
    else if (flag == "--gbuffer-variants") {
      const std::string& v = value();
      if (v != "on" && v != "off") throw UsageError("--gbuffer-variants expects on or off, got '" + v + "'");
      o.gbuffer_variants = v == "on";
    }
    else if (flag == "--anisotropy") o.anisotropy = float(parse_uint(flag, value(), 1, 16));
    else if (flag == "--sun-elevation") o.sun_elevation_deg = float(parse_number(flag, value(), -90.0, 90.0));
    else if (flag == "--sun-azimuth") o.sun_azimuth_deg = float(parse_number(flag, value(), -360.0, 360.0));
    else if (flag == "--time") o.time_iso = value();
    else if (flag == "--lat") o.latitude_deg = parse_number(flag, value(), -90.0, 90.0);
    else if (flag == "--lon") o.longitude_deg = parse_number(flag, value(), -180.0, 180.0);
    else if (flag == "--visibility-km") o.visibility_km = parse_number(flag, value(), 0.01, 1000.0);
    else if (flag == "--orders") o.orders = parse_uint(flag, value(), 1, 32);
    else if (flag == "--lut-fp32") o.fp32_luts = true;
    else if (flag == "--scattering-size") o.scattering_size = parse_size4(flag, value());
    else if (flag == "--density-size") o.density_size = parse_size4(flag, value());
    else if (flag == "--density-directions") o.density_directions = parse_uint(flag, value(), 2, 16);
    else if (flag == "--wavelengths") o.wavelengths = parse_uint(flag, value(), 3, 30);
    else if (flag == "--segments") {
      const std::string& v = value();
      const size_t comma = v.find(',');
      if (comma == std::string::npos) throw UsageError("--segments expects SINGLE,MULTIPLE, got '" + v + "'");
      o.segments = std::array<uint32_t, 2>{parse_uint(flag, v.substr(0, comma), 4, 1000),
                                           parse_uint(flag, v.substr(comma + 1), 2, 1000)};
    }
    else if (flag == "--adaptive") o.adaptive_epsilon = parse_number(flag, value(), 1e-9, 1.0);
    else if (flag == "--lut-preset") {
      o.lut_preset = value();
      if (o.lut_preset != "default" && o.lut_preset != "fast")
        throw UsageError("--lut-preset expects default or fast, got '" + o.lut_preset + "'");
    }
    else if (flag == "--max-orders") o.max_orders = parse_uint(flag, value(), 2, 64);
    else if (flag == "--eye") o.eye = parse_vec3(flag, value());
    else if (flag == "--look-at") o.look_at = parse_vec3(flag, value());
    else if (flag == "--fov") o.fov_deg = float(parse_number(flag, value(), 1.0, 179.0));
    else if (flag == "--altitude-offset") o.altitude_offset_m = parse_number(flag, value(), -1e4, 1e8);
    else if (flag == "--view") o.view = value();
    else if (flag == "--frames") o.frames = parse_uint(flag, value(), 1, 100000);
    else if (flag == "--timings") o.timings = true;
    else if (flag == "--camera-step") o.camera_step = parse_vec3(flag, value());
    else if (flag == "--transparency") {
      o.transparency = value();
      if (!passes::parse_technique(o.transparency))
        throw UsageError("--transparency expects one of " + passes::technique_names(", ") + ", got '" +
                         o.transparency + "'");
    } else if (flag == "--shadows") {
      const std::string v = value();
      if (v != "on" && v != "off") throw UsageError("--shadows expects on or off, got '" + v + "'");
      o.shadows = v == "on";
    } else if (flag == "--shadow-cascades")
      o.shadow_cascades = parse_uint(flag, value(), 1, 4);
    else if (flag == "--shadow-resolution")
      o.shadow_resolution = parse_uint(flag, value(), 256, 8192);
    else if (flag == "--shadow-distance")
      o.shadow_distance_m = parse_number(flag, value(), 1.0, 1e5);
    else if (flag == "--shadow-filter") {
      o.shadow_filter = value();
      if (*o.shadow_filter != "hard" && *o.shadow_filter != "pcf" && *o.shadow_filter != "pcss")
        throw UsageError("--shadow-filter expects hard, pcf or pcss, got '" + *o.shadow_filter + "'");
    } else if (flag == "--sky-path") {
      o.sky_path = value();
      if (o.sky_path != "full" && o.sky_path != "fast")
        throw UsageError("--sky-path expects full or fast, got '" + o.sky_path + "'");
    } else if (flag == "--sky-view-size") {
      const std::vector<uint32_t> v = parse_uint_list(flag, value(), "W,H", 2, 4096);
      if (v[1] % 2 != 0 || v[1] < 4)
        throw UsageError("--sky-view-size W,H needs an even H >= 4 (one half per ray family), got " +
                         std::to_string(v[1]));
      o.sky_view_size = std::array<uint32_t, 2>{v[0], v[1]};
    } else if (flag == "--sky-skipping") {
      const std::string v = value();
      if (v != "on" && v != "off") throw UsageError("--sky-skipping expects on or off, got '" + v + "'");
      o.sky_skipping = v == "on";
    } else if (flag == "--lighting-draws") {
      const std::string v = value();
      if (v != "split" && v != "single")
        throw UsageError("--lighting-draws expects split or single, got '" + v + "'");
      o.split_lighting = v == "split";
    } else if (flag == "--froxels") {
      const std::vector<uint32_t> v = parse_uint_list(flag, value(), "X,Y,Z", 2, 256);
      o.froxels = std::array<uint32_t, 3>{v[0], v[1], v[2]};
    } else if (const std::optional<passes::KnobSpec> knob = knob_of_flag(flag)) {
      const double v = parse_number(flag, value(), knob->min, knob->max);
      if (passes::knob_value_error(*knob, v).empty())
        o.transparency_knobs[std::string(knob->name)] = v;
      else
        throw UsageError(flag + " expects " + passes::knob_allowed_text(*knob) + ", got " + args[i]);
    } else
      throw UsageError("unknown option '" + flag + "' for '" + o.command + "'");
  }
  if (o.adaptive_epsilon && o.orders) throw UsageError("give --orders N or --adaptive EPS, not both");
  if (o.max_orders && !o.adaptive_epsilon) throw UsageError("--max-orders needs --adaptive EPS");
  if (o.adaptive_epsilon && o.command != "sky" && o.command != "luts")
    throw UsageError("--adaptive EPS applies to sky and luts (they measure each order); render takes --orders N");
  if (o.command == "sky") {
    if (o.sky_in.empty() || o.sky_out.empty()) throw UsageError("sky needs --in QUERIES.csv and --out RESULT.csv");
    return o;
  }
  if (o.command == "luts") {
    if (o.luts_out.empty() && !o.into_cache) throw UsageError("luts needs --out DIR or --into-cache");
    if (o.into_cache && o.lut_cache == "off") throw UsageError("--into-cache needs a cache: --lut-cache DIR, not off");
    return o;
  }
  if (o.scene.empty()) throw UsageError("--scene PATH is required");
  if (o.command == "render" && o.out_exr.empty()) throw UsageError("--out FILE.exr is required");
  if (o.command == "graph" && o.out_dot.empty()) throw UsageError("--dot FILE.dot is required");
  const auto ends_with = [](const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (o.eye.has_value() != o.look_at.has_value()) throw UsageError("--eye and --look-at go together");
  if (o.camera_step && !o.timings) throw UsageError("--camera-step moves the camera between timed frames: it needs --timings");
  if (!o.time_iso.empty() && (!o.latitude_deg || !o.longitude_deg))
    throw UsageError("--time needs --lat and --lon");
  if (!o.time_iso.empty() && o.sun_elevation_deg) throw UsageError("give either --time or --sun-elevation, not both");
  if (!o.view.empty() && !ends_with(o.scene, ".json"))
    throw UsageError("--view NAME needs a scene file (--scene FILE.json); use --camera N for glTF cameras");
  if (!o.view.empty() && o.camera) throw UsageError("give --view or --camera, not both");
  if (!o.out_exr.empty() && !ends_with(o.out_exr, ".exr")) throw UsageError("--out must name a .exr file");
  if (!o.out_png.empty() && !ends_with(o.out_png, ".png")) throw UsageError("--png must name a .png file");
  return o;
}

}  // namespace skyglass::cli
