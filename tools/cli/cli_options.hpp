#pragma once
// Command-line parsing for the `skyglass` executable, separate from main() so
// tests can check every rejection without spawning a process.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace skyglass::cli {

/// Thrown for bad arguments; main() prints the message and the usage, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string command;           ///< "render", "graph", "stats", "sky" or "luts"
  std::string scene;             ///< --scene PATH.gltf|.glb|.json (a scene file)
  std::string view;              ///< --view NAME: a named view of a scene file
  uint32_t width = 1280;         ///< --width
  uint32_t height = 720;         ///< --height
  std::string out_exr;           ///< --out FILE.exr (render)
  std::string out_png;           ///< --png FILE.png (render, optional)
  std::string out_dot;           ///< --dot FILE.dot (graph)
  std::optional<uint32_t> camera;  ///< --camera N (glTF camera index)
  bool timings = false;          ///< --timings: per-pass wall-clock times
  uint32_t frames = 1;           ///< --frames N: timed frames after one warm-up (with --timings)
  /// --camera-step DX,DY,DZ (with --timings): the camera moves this far (world metres)
  /// before each timed frame, so per-frame work keyed on the camera reruns every frame.
  std::optional<std::array<float, 3>> camera_step;
  /// --exposure EV100|auto: unset = auto with the atmosphere, a multiplier of 1 without.
  std::optional<float> exposure_ev100;
  bool auto_exposure = false;    ///< --exposure auto
  bool atmosphere = true;        ///< --atmosphere on|off
  bool frustum_culling = true;   ///< --frustum-culling on|off (off: every opaque draw, to compare)
  bool gbuffer_variants = true;  ///< --gbuffer-variants on|off (off: the general G-buffer shader, to compare)
  /// --anisotropy N: material-texture anisotropic filtering, 1 = off; 0 (unset) =
  /// the device's default (renderer::default_anisotropy).
  float anisotropy = 0.0f;
  std::optional<float> sun_elevation_deg;  ///< --sun-elevation DEG
  float sun_azimuth_deg = 180.0f;          ///< --sun-azimuth DEG (clockwise from north = -Z)
  std::string time_iso;                    ///< --time ISO8601 (with --lat/--lon)
  std::optional<double> latitude_deg, longitude_deg;  ///< --lat, --lon
  std::optional<double> visibility_km;     ///< --visibility-km X
  double altitude_offset_m = 0.0;          ///< --altitude-offset M
  /// --eye X,Y,Z --look-at X,Y,Z [--fov DEG]: an explicit camera (world metres, +Y up).
  std::optional<std::array<float, 3>> eye, look_at;
  float fov_deg = 50.0f;
  std::optional<uint32_t> orders;  ///< --orders N: scattering orders of the atmosphere LUTs
  bool fp32_luts = false;          ///< --lut-fp32: RGBA32F scattering tables
  std::string sky_in, sky_out;     ///< sky: --in QUERIES.csv --out RESULT.csv
  std::string luts_out;            ///< luts: --out DIR
  /// --lut-cache DIR|off (render, graph, sky, luts): where the atmosphere tables are
  /// kept across processes; unset = SKYGLASS_LUT_CACHE or $XDG_CACHE_HOME/skyglass/luts.
  std::optional<std::string> lut_cache;
  bool into_cache = false;         ///< luts --into-cache: precompute into the cache (--out optional)
  // Further LUT knobs (engine_request.cpp passes them on as AtmosphereOptions::luts):
  std::optional<std::array<uint32_t, 4>> scattering_size;  ///< --scattering-size R,MU,MU_S,NU
  std::optional<std::array<uint32_t, 4>> density_size;     ///< --density-size R,MU,MU_S,NU
  std::optional<uint32_t> density_directions;              ///< --density-directions N
  std::optional<uint32_t> wavelengths;                     ///< --wavelengths N
  std::optional<std::array<uint32_t, 2>> segments;         ///< --segments SINGLE,MULTIPLE (per ray)
  std::optional<double> adaptive_epsilon;                  ///< --adaptive EPS: adaptive orders
  std::optional<uint32_t> max_orders;                      ///< --max-orders N (with --adaptive)
  std::string lut_preset = "default";                      ///< --lut-preset default|fast (the base the knobs modify)
  /// --transparency forward|wboit|linked-list|reference|inferred: how BLEND materials are drawn.
  std::string transparency = "linked-list";
  /// --<knob> V for each registered technique knob (--list-depth 32, --inferred-lighting-scale 2, ...):
  /// the knobs given, by name (EngineOptions::transparency_knobs).
  std::map<std::string, double> transparency_knobs;
  // The sun's shadow (EngineOptions::shadows): --shadows on|off, --shadow-cascades N,
  // --shadow-resolution N, --shadow-filter hard|pcf|pcss, --shadow-distance M.
  bool shadows = false;
  std::optional<uint32_t> shadow_cascades, shadow_resolution;
  std::optional<std::string> shadow_filter;
  std::optional<double> shadow_distance_m;
  /// --sky-path full|fast: per-pixel Bruneton tables, or the per-frame sky-view
  /// LUT + aerial-perspective froxels (docs/fast-sky-path.md).
  std::string sky_path = "full";
  std::optional<std::array<uint32_t, 2>> sky_view_size;  ///< --sky-view-size W,H (fast path; H even)
  std::optional<std::array<uint32_t, 3>> froxels;        ///< --froxels X,Y,Z (fast path)
  /// --sky-skipping on|off (fast path): discard the sky-view table on the GPU when no
  /// pixel shows the background (docs/sky-skipping.md); off forces it on.
  bool sky_skipping = true;
  bool split_lighting = true;  ///< --lighting-draws: atmosphere lighting as two draws split by depth
};

/// Parses argv (without the program name). Throws UsageError with a message
/// that names the offending argument.
Options parse_options(const std::vector<std::string>& args);

/// The help text.
std::string usage();

}  // namespace skyglass::cli
