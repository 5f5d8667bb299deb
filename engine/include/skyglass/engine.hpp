#pragma once
// skyglass::Engine: the embeddable renderer for camera-in-the-loop rigs.
//
//   skyglass::EngineOptions options;             // device, size, transparency, atmosphere
//   skyglass::Engine engine(options);            // throws skyglass::Error
//   engine.load_scene("traffic.json");           // glTF, GLB or a scene file
//   skyglass::FrameRequest request;              // camera, sun, exposure, outputs
//   request.pose = skyglass::CameraPose::look_at({0, 1.5, 10}, {0, 1, 0});
//   skyglass::Frame frame = engine.render(request);
//
// Determinism: the same scene, options and request give bit-identical images on
// the same device and driver, whatever was rendered before.
//
// Thread safety:
//  * One Engine may be shared by threads: every public call is serialized by an
//    internal mutex, so calls from different threads never overlap on the GPU.
//  * render_async() queues the request and returns at once. Queued requests are
//    rendered in submission order on the Engine's own worker thread, which then
//    calls the callback (on that worker thread). A render() from another thread
//    may run between two queued frames.
//  * load_scene() and wait_idle() first wait until every request queued before
//    them has been rendered and its callback has returned, so those frames see
//    the old scene. Do not call load_scene() or wait_idle() from a callback (it
//    would wait for itself: they throw Error InvalidRequest there instead);
//    render() and render_async() from a callback are fine. An exception a callback
//    throws is caught and dropped (there is no caller to hand it to): handle
//    errors inside the callback.
//  * The destructor renders every queued request and runs its callback, then
//    releases the device.
//  * Distinct Engines are independent (each has its own Vulkan device).
#include "skyglass/error.hpp"
#include "skyglass/types.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace skyglass {

/// What render_async() hands its callback: a frame, or the error that stopped it.
struct FrameResult {
  Frame frame;                 ///< empty when `error` is set
  std::optional<Error> error;  ///< the Error render() would have thrown
  bool ok() const { return !error.has_value(); }
};

using FrameCallback = std::function<void(FrameResult&&)>;

/// A named camera view of the loaded scene, as a pose and field of view.
struct SceneView {
  enum class Source {
    SceneFile,   ///< a view the scene file names
    GltfCamera,  ///< a camera of the glTF model, in the model's order
    Framing,     ///< no view or camera: the whole scene framed for the output's aspect
  };
  std::string name;
  Source source = Source::SceneFile;
  CameraPose pose;
  double vertical_fov_rad = 0.8;
  double near_m = 0.05;
  double far_m = 0.0;
};

/// An axis-aligned box in world metres.
struct Bounds {
  Vec3 min{}, max{};
};

/// How load_scene() reads a scene.
struct LoadOptions {
  /// Leave out the draws of BLEND materials: what the rest of the frame costs
  /// without a transparency technique (benchmarks use it).
  bool opaque_only = false;
};

/// What a view sees of the loaded scene (frustum culling, no occlusion).
struct VisibleCounts {
  uint64_t objects = 0, objects_total = 0;  ///< scene-file objects (a glTF file: one per draw)
  uint64_t draws = 0, draws_total = 0;
  uint64_t triangles = 0, vertices = 0;
  uint64_t blend_draws = 0, blend_triangles = 0;  ///< of the visible draws, those of BLEND materials
};

class SKYGLASS_API Engine {
 public:
  /// Creates the Vulkan device and the renderer. Throws Error: InvalidOptions
  /// (bad size, ...) or Device (no device matches EngineOptions::device, no Vulkan
  /// 1.3 driver, the validation layer missing).
  explicit Engine(const EngineOptions& options);
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  /// Loads a glTF 2.0 file (.gltf, .glb) or a Skyglass scene file (.json, see
  /// docs/scene-file.md) and makes it the scene of the following frames. A scene
  /// file also brings named views, the sun, visibility and exposure, which frames
  /// use where their request leaves them unset. Throws Error InvalidScene naming
  /// the file and the problem; the previously loaded scene then stays loaded and
  /// the Engine stays usable.
  void load_scene(const std::filesystem::path& path, const LoadOptions& load = {});
  /// True once a scene has loaded.
  bool has_scene() const;
  /// The loaded scene's views: the scene file's named views, then the glTF
  /// cameras (named by the model, else "camera N"), and when there is neither,
  /// one "overview" framing the whole scene. Empty before a scene.
  std::vector<SceneView> views() const;
  /// The world bounds of the loaded scene's draws; nullopt before a scene or
  /// for a scene without draws.
  std::optional<Bounds> scene_bounds() const;
  /// What `request`'s camera sees of the loaded scene. Throws Error InvalidRequest
  /// before a scene or for a bad camera.
  VisibleCounts visible_counts(const FrameRequest& request) const;

  /// Changes the options of the following frames (size, transparency and its
  /// knobs, atmosphere, checks, LUT cache), keeping the device, the scene and
  /// every pipeline and table that stays valid. First waits for queued frames.
  /// The device's own options (device, validation, validation_fatal,
  /// pipeline_cache_path, memory_budget_bytes) cannot change: Error InvalidOptions
  /// names the one that differs; bad options throw InvalidOptions and change nothing.
  void set_options(const EngineOptions& options);

  /// Renders one frame and returns it in host memory. Throws Error
  /// (InvalidRequest, Device, Validation); the Engine stays usable after an
  /// InvalidRequest.
  Frame render(const FrameRequest& request);
  /// Queues a frame; `callback` receives it (or its error) on the worker thread.
  /// The request is copied; validation of the request happens when it renders.
  void render_async(const FrameRequest& request, FrameCallback callback);
  /// Waits until every queued frame has been rendered and its callback returned.
  void wait_idle();
  /// The compiled render graph a first frame of `request` has (every pass, the
  /// barriers and the resources), as Graphviz dot; renders nothing. Throws as render().
  std::string graph_dot(const FrameRequest& request);

  const EngineOptions& options() const;
  /// The Vulkan device in use, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string device_name() const;
  /// The device's name, driver and Vulkan version.
  DeviceInfo device() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyglass
