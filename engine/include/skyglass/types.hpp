#pragma once
// The plain data of the public API: what an Engine is created with
// (EngineOptions), what each frame asks for (FrameRequest), and what comes back
// (Frame with FrameStats). No Vulkan, glm or other third-party type appears here,
// so a host needs only these headers and the Skyglass::engine library.
//
// Conventions (the same as glTF's and the renderer's):
//  * World space is right-handed, metres, +Y up. World y = 0 is the ground.
//  * A camera looks down its local -Z with +Y up and +X right.
//  * Images are row-major, top row first, RGBA interleaved.
//  * Pixel coordinates follow OpenCV: pixel (0, 0)'s centre is at (0, 0), u to
//    the right, v down; the image spans [-0.5, width - 0.5] x [-0.5, height - 0.5].
#include "skyglass/enums.hpp"
#include "skyglass/export.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace skyglass {

using Vec3 = std::array<double, 3>;
/// A unit quaternion (w, x, y, z).
using Quat = std::array<double, 4>;

/// The name of a transparency technique ("forward", "wboit", "linked-list",
/// "reference", "inferred"), as the CLI and the frame statistics spell it.
SKYGLASS_API const char* transparency_name(Transparency technique) noexcept;
/// The technique called `name`; nullopt when none is.
SKYGLASS_API std::optional<Transparency> transparency_from_name(const std::string& name);
/// Every technique this build has, in the engine's registry order.
SKYGLASS_API std::vector<Transparency> transparency_techniques();

/// A knob of one or more transparency techniques (EngineOptions::transparency_knobs).
struct TransparencyKnob {
  std::string name;  ///< "list-depth", also the CLI flag --list-depth
  std::string help;  ///< one line: what it does
  double default_value = 0.0;
  double min = 0.0, max = 0.0;           ///< inclusive
  bool integer = false;                  ///< whole numbers only
  std::vector<double> allowed;           ///< when not empty, the only values allowed
  std::vector<Transparency> techniques;  ///< the techniques that read it
};
/// Every knob of every technique, in the engine's registry order.
SKYGLASS_API std::vector<TransparencyKnob> transparency_knobs();

/// Knobs of the atmosphere tables (Bruneton LUTs) on top of the preset that
/// AtmosphereOptions::fast_luts picks; each unset knob keeps the preset's value.
/// Every knob trades precompute time for accuracy; docs/atmosphere-luts.md
/// gives the measured cost and error of each.
struct LutOptions {
  std::optional<uint32_t> orders;  ///< scattering orders, 1..32 (1 = single scattering)
  /// Adaptive orders: add orders until the last one changes no texel by more
  /// than this fraction (1e-9..1), at most `max_orders` (2..64). Not with `orders`.
  std::optional<double> adaptive_epsilon;
  std::optional<uint32_t> max_orders;
  bool fp32_scattering = false;  ///< RGBA32F scattering tables (else RGBA16F)
  /// Scattering table size (r, mu, mu_s, nu), each 2..512; and the grid of the
  /// scattering density (the main speed knob: the density is smooth).
  std::optional<std::array<uint32_t, 4>> scattering_size, density_size;
  std::optional<uint32_t> density_directions;  ///< theta samples of the density's sphere integral, 2..16
  /// Wavelengths sampled: 3 (the channels' own) or a multiple of 3 up to 30,
  /// evenly over 400-700 nm (one precompute per band of three).
  std::optional<uint32_t> wavelengths;
  /// Integration segments per table ray: single scattering (4..1000), multiple (2..1000).
  std::optional<std::array<uint32_t, 2>> segments;
  /// Transmittance (mu, r) and irradiance (mu_s, r) table sizes, each 2..4096.
  std::optional<std::array<uint32_t, 2>> transmittance_size, irradiance_size;
};

/// Atmosphere (Bruneton precomputed scattering) or a plain sun + ambient light.
struct AtmosphereOptions {
  /// false: one sun + constant ambient, black background (fastest, no precompute).
  bool enabled = true;
  /// true: the fast LUT preset (half-resolution tables, 4 scattering orders,
  /// ~1 % error); false: the full tables (adaptive orders).
  bool fast_luts = true;
  LutOptions luts;  ///< refinements of the preset above
  /// World y = 0 lies this high above the planet's surface, metres, in
  /// [-10 km, 100 000 km] (a camera far above it sees the planet from space).
  double ground_altitude_m = 0.0;
  /// Draw the sun's disc in the sky.
  bool sun_disc = true;
  /// Default meteorological visibility in km when a frame gives none (and the
  /// scene file neither); 0 = the clear Earth atmosphere (no extra haze).
  double visibility_km = 0.0;
  SkyPath sky_path = SkyPath::Full;
  /// Fast path table sizes: sky view (azimuth x zenith, height even) and froxels (x, y, slices).
  uint32_t sky_view_width = 192, sky_view_height = 108;
  std::array<uint32_t, 3> froxels{32, 32, 32};
  /// Fast path: skip the sky-view table when the GPU proves from the frame's
  /// depth that no pixel shows the sky (docs/sky-skipping.md); false: always draw it.
  bool sky_skipping = true;
  /// Shade sky and surface pixels in two draws picked by the depth test, so
  /// neither runs the other's shader code; false: one draw (the same image,
  /// slower on lavapipe; docs/lighting-cost.md).
  bool split_lighting = true;
};

/// The sun's cascaded shadow map (docs/shadows.md). Opaque and MASK surfaces cast
/// (MASK with its cut-out); BLEND surfaces receive but cast none. The shadow
/// darkens the sun's direct light only, on opaque pixels and on every
/// transparency technique's fragments; sky light is unaffected.
struct ShadowOptions {
  /// Off by default for now: with it on, every image with sunlit geometry changes.
  bool enabled = false;
  uint32_t cascades = 4;       ///< 1..4
  uint32_t resolution = 2048;  ///< texels per cascade side: 256..8192
  ShadowFilter filter = ShadowFilter::Pcss;
  /// Surfaces farther than this along the view are unshadowed: 1..100000 m.
  double max_distance_m = 150.0;
  double split_lambda = 0.75;          ///< cascade splits, 0 uniform .. 1 logarithmic
  double normal_offset_texels = 0.5;   ///< 0..16: lookups leave the surface along its normal (no acne)
  double depth_bias_texels = 1.0;      ///< 0..16
  double pcf_radius_texels = 1.5;      ///< pcf: 0.5..16
  double pcss_max_radius_texels = 12;  ///< pcss: the widest penumbra, 1..64
};

/// Switches that exist to check a claim: with either off the image is the same
/// and the frame slower. Tests and benchmarks turn them off; rigs leave them on.
struct EquivalenceChecks {
  /// Leave out of the G-buffer the opaque draws outside the view frustum.
  bool frustum_culling = true;
  /// Draw each material with a G-buffer shader variant holding only what it uses.
  bool gbuffer_material_variants = true;
};

struct SKYGLASS_API EngineOptions {
  /// Case-insensitive substring of the Vulkan device name ("llvmpipe", "NVIDIA");
  /// empty = the best device (discrete first).
  std::string device;
  /// Output size in pixels (each at least 1, at most 16384).
  uint32_t width = 1280;
  uint32_t height = 720;
  /// How BLEND materials are drawn. Scenes without any pay nothing for it.
  Transparency transparency = Transparency::LinkedList;
  /// The techniques' knobs by name, e.g. {"list-depth", 32} or {"inferred-lighting-scale", 2};
  /// transparency_knobs() lists them with their meaning, defaults and ranges. A knob left
  /// out takes its default; a knob of another technique than `transparency` is ignored.
  /// An unknown name or a value the knob does not allow fails with InvalidOptions.
  std::map<std::string, double> transparency_knobs;
  AtmosphereOptions atmosphere;
  ShadowOptions shadows;
  EquivalenceChecks checks;
  /// Anisotropic filtering of material textures: up to this many samples along a
  /// footprint's long axis, 1 = off; clamped to the device's maximum (and 16).
  /// 0 = the device's default: its maximum up to 16, but off on Mesa llvmpipe 22
  /// (lavapipe), whose anisotropic filter adds noise along magnified texture edges.
  float texture_anisotropy = 0.0f;
  /// The Khronos validation layer with synchronization validation (slow; needs
  /// the vulkan-validationlayers package).
  bool validation = false;
  /// With `validation`: the first validation message fails the call that caused
  /// it with ErrorCode::Validation (tests use this).
  bool validation_fatal = false;
  /// On-disk Vulkan pipeline cache; empty = none.
  std::string pipeline_cache_path;
  /// Directory where the atmosphere tables are kept across processes, so that a
  /// later Engine with the same atmosphere and LUT settings uploads them instead
  /// of spending seconds on the precompute (docs/lut-cache.md); empty = none.
  /// Many processes may share it; it may be read-only (a cache shipped in an
  /// image); a damaged file is reported and recomputed, a directory that cannot
  /// be written only warns.
  std::string lut_cache_dir;
  /// Size limit of lut_cache_dir in bytes: least recently used files are evicted
  /// beyond it; 0 = no limit.
  uint64_t lut_cache_max_bytes = 2ull << 30;
  /// Most device memory the Engine may hold, in bytes; 0 = what the device's heaps hold.
  /// A frame that would need more throws Error OutOfMemory naming the resource and
  /// its size, and the Engine stays usable.
  uint64_t memory_budget_bytes = 0;
  /// One line on stderr naming the device when the Engine starts.
  bool verbose = false;

  /// Defaults, overridden by SKYGLASS_DEVICE=<substring>, SKYGLASS_VALIDATION=1
  /// (which also makes validation fatal), SKYGLASS_PIPELINE_CACHE=<path> and
  /// SKYGLASS_MEMORY_BUDGET_MIB=<MiB>; lut_cache_dir is SKYGLASS_LUT_CACHE=<dir>
  /// ("off" = none), else $XDG_CACHE_HOME/skyglass/luts (or ~/.cache/skyglass/luts),
  /// lut_cache_max_bytes SKYGLASS_LUT_CACHE_MAX_MIB=<MiB>.
  static EngineOptions from_environment();
};

/// The sun seen from a place at a time (NOAA solar position, with refraction).
struct SunPosition {
  double elevation_deg = 0.0;  ///< apparent, above the horizon
  double azimuth_deg = 0.0;    ///< clockwise from true north
  Vec3 direction{};            ///< unit vector towards the sun, world (with the time's north_offset_deg)
};

/// The world direction towards a sun at `elevation_deg` above the horizon and
/// `azimuth_deg` clockwise from north (world -Z; +X is east).
SKYGLASS_API Vec3 sun_direction(double elevation_deg, double azimuth_deg);

/// The Vulkan device an Engine renders on.
struct DeviceInfo {
  std::string name;            ///< "llvmpipe (LLVM 15.0.6, 256 bits)", "NVIDIA H100 ..."
  std::string driver;          ///< driver name and version, "llvmpipe Mesa 22.3.6 (LLVM 15.0.6)"
  std::string vulkan_version;  ///< "1.3.230"
  bool software = false;       ///< a CPU implementation (lavapipe, SwiftShader)
};

/// Where the camera is and where it looks.
struct SKYGLASS_API CameraPose {
  Vec3 position{0.0, 1.5, 0.0};
  /// Camera-to-world rotation (w, x, y, z). Identity looks down world -Z.
  Quat orientation{1.0, 0.0, 0.0, 0.0};

  /// A pose at `eye` looking at `target`, `up` giving the roll. Throws Error
  /// (InvalidRequest) when eye == target or up is parallel to the view direction.
  static CameraPose look_at(const Vec3& eye, const Vec3& target, const Vec3& up = {0.0, 1.0, 0.0});
};

/// Pinhole intrinsics in pixels (OpenCV's K matrix, pixel-centre convention as in
/// the file comment): u = fx * X / Z + cx, v = fy * Y / Z + cy with X right, Y down,
/// Z forward in camera space.
struct Intrinsics {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
};

enum class LensModel {
  Pinhole,        ///< no distortion
  BrownConrady,   ///< radial k1, k2, k3 and tangential p1, p2 (OpenCV cv::projectPoints)
  KannalaBrandt,  ///< equidistant fisheye, theta_d = theta (1 + k1 theta^2 + ... + k4 theta^8) (OpenCV cv::fisheye)
};

/// Lens distortion on top of FrameRequest::intrinsics, with OpenCV's parameter
/// names and meaning. For normalized pinhole coordinates x = X / Z, y = Y / Z:
///  * BrownConrady: r^2 = x^2 + y^2, radial = 1 + k1 r^2 + k2 r^4 + k3 r^6,
///    x' = x radial + 2 p1 x y + p2 (r^2 + 2 x^2), y' = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y.
///  * KannalaBrandt: theta = atan(r), theta_d as above, x' = x theta_d / r.
/// Then u = fx x' + cx, v = fy y' + cy. The image is rendered as a wider pinhole
/// view (at most twice the output size per axis) and resampled (bilinear
/// radiance, nearest distance); output pixels whose ray is more than 80 degrees
/// off the axis, or where the model does not invert, are black with infinite
/// distance.
struct Distortion {
  LensModel model = LensModel::Pinhole;
  double k1 = 0.0, k2 = 0.0, k3 = 0.0, k4 = 0.0;  ///< k4: Kannala-Brandt only
  double p1 = 0.0, p2 = 0.0;                      ///< Brown-Conrady only
};

/// Pixel coordinates of camera-space point (X right, Y down, Z forward, OpenCV's
/// frame) through `k` and `distortion`; nullopt behind the camera (Z <= 0).
/// The same model the renderer warps with: rigs and tests use it as ground truth.
SKYGLASS_API std::optional<std::array<double, 2>> project_point(const Intrinsics& k, const Distortion& distortion,
                                                                const Vec3& camera_point);

/// The sun by date, time and place (NOAA solar position, with refraction).
struct SolarTime {
  /// ISO 8601 with a zone: "2024-06-21T12:00:00Z", "2024-06-21T14:00+02:00".
  std::string iso8601;
  double latitude_deg = 0.0;   ///< north positive
  double longitude_deg = 0.0;  ///< east positive
  /// World -Z points this many degrees clockwise from true north (0: -Z is north,
  /// +X east).
  double north_offset_deg = 0.0;
};

/// The sun at `time`; throws Error InvalidRequest for a malformed time.
SKYGLASS_API SunPosition sun_position(const SolarTime& time);

struct Exposure {
  /// Unset: the scene file's exposure if it has one, else Auto with the
  /// atmosphere and Multiplier 1 without.
  std::optional<ExposureMode> mode;
  double value = 1.0;            ///< EV100 or multiplier
  double compensation_ev = 0.0;  ///< added to auto exposure
};

/// Which images a frame returns (each costs a copy out of device memory).
struct Outputs {
  bool linear_rgba32f = true;     ///< Frame::rgba32f
  bool linear_rgba16f = false;    ///< Frame::rgba16f (IEEE half bits, round to nearest even)
  bool distance = false;          ///< Frame::distance_m
  bool tonemapped_rgba8 = false;  ///< Frame::rgba8
};

/// Everything that may change from one frame to the next.
struct FrameRequest {
  CameraPose pose;
  /// Full vertical field of view in radians, in (0, pi); ignored with `intrinsics`.
  double vertical_fov_rad = 0.8;
  /// Pinhole intrinsics for the EngineOptions resolution; overrides the field of view.
  std::optional<Intrinsics> intrinsics;
  /// Lens distortion (needs `intrinsics`); unset or Pinhole: none.
  std::optional<Distortion> distortion;
  double near_m = 0.05;
  /// 0 = infinite far plane (outdoor views reach the horizon).
  double far_m = 0.0;
  /// Unit vector towards the sun (world); or `solar_time`; neither: the scene
  /// file's sun, else elevation 35 deg, azimuth 200 deg. Giving both is an error.
  std::optional<Vec3> sun_direction;
  std::optional<SolarTime> solar_time;
  /// Meteorological visibility in km (atmosphere only); unset: the scene file's,
  /// else AtmosphereOptions::visibility_km. A change rebuilds the atmosphere tables.
  std::optional<double> visibility_km;
  Exposure exposure;
  Outputs outputs;
  /// Exact per-pass wall-clock times (each pass submitted and waited for on its
  /// own: slower frames, same image).
  bool time_each_pass = false;
};

struct PassTime {
  std::string name;
  double wall_ms = 0.0;        ///< only with FrameRequest::time_each_pass, else 0
  double cpu_ms = 0.0;         ///< process CPU time while it ran (with time_each_pass)
  double record_cpu_ms = 0.0;  ///< CPU time recording its commands
};

struct FrameStats {
  uint64_t frame_index = 0;          ///< frames rendered by this Engine before this one
  double frame_ms = 0.0;             ///< record + submit + GPU + wait of the frame
  double total_ms = 0.0;             ///< the whole render() call, readback and conversion included
  std::vector<PassTime> passes;      ///< passes that ran, in order
  std::vector<std::string> culled;   ///< passes the graph compiler removed
  std::vector<std::string> skipped;  ///< cached passes (atmosphere tables) that did not run
  /// The atmosphere tables were computed in this frame (first frame, or the
  /// atmosphere or visibility changed); false when they were reused or off.
  bool precompute_ran = false;
  /// The sun this frame was lit by: the request's, else the scene file's, else
  /// the default (unit vector towards the sun, world).
  Vec3 sun_direction{};
  /// Atmosphere tables (by stage name) this frame read from the on-disk LUT
  /// cache instead of computing them, and those it computed and stored there.
  std::vector<std::string> lut_tables_from_cache, lut_tables_stored;
  bool fast_sky = false;                    ///< the fast sky path lit this frame
  double fast_sky_far_m = 0.0;              ///< fast path: the froxels' depth range, metres
  uint32_t opaque_draws = 0;                ///< OPAQUE and MASK draws of the scene
  uint32_t opaque_draws_drawn = 0;          ///< of those, the ones inside the view frustum
  uint64_t transient_bytes = 0;             ///< per-frame render targets
  uint64_t persistent_bytes = 0;            ///< tables and history kept across frames
  uint64_t device_bytes_used = 0;           ///< all device memory the Engine's resources use
  uint32_t shadow_cascades = 0;             ///< sun shadow cascades drawn (0: no shadow pass ran)
  bool has_transparency = false;            ///< the scene had BLEND draws, so a technique ran
  std::string transparency;                 ///< its name ("linked-list", ...)
  uint64_t transparent_fragments = 0;       ///< visible transparent fragments (linked list, reference, inferred)
  /// Fragments missing from the image: linked list and reference, those over the
  /// pool's memory budget (0 normally); inferred, those whose stipple slot a
  /// nearer layer took.
  uint64_t transparent_fragments_lost = 0;
  uint64_t transparency_bytes = 0;  ///< all memory the technique holds
  uint32_t renders = 1;             ///< > 1: the technique (a grown fragment pool) rendered the frame again
  /// The technique's own figures by name. Linked list and reference: "merged"
  /// (fragments beyond the sorted K x rounds, merged into a tail layer), "pool-nodes"
  /// (node pool capacity), "pool-bytes", "pool-occupancy" (stored nodes / capacity);
  /// inferred: "borrowed" (fragments lit from the wider search window).
  std::map<std::string, double> transparency_figures;
  /// The technique's own figures in one line, for logs ("1234 fragments, 0 lost, ..."); empty for none.
  std::string transparency_summary;
};

struct Frame {
  uint32_t width = 0, height = 0;
  std::vector<float> rgba32f;     ///< linear HDR radiance, 4 floats a pixel
  std::vector<uint16_t> rgba16f;  ///< the same as IEEE half floats
  std::vector<float> distance_m;  ///< metres from the camera centre along the ray; +inf for sky
  std::vector<uint8_t> rgba8;     ///< exposed, tonemapped, sRGB-encoded
  /// "relative" (plain lighting) or "W m^-2 sr^-1 nm^-1" (atmosphere: spectral
  /// radiance at the wavelengths in `wavelengths_nm`, "680 550 440").
  std::string radiance_units;
  std::string wavelengths_nm;
  FrameStats stats;
};

}  // namespace skyglass
