// skyglass::Engine: a thin layer over renderer::Renderer. It owns the Vulkan
// context, turns FrameRequests into the renderer's view and settings, maps every
// internal exception to skyglass::Error at the boundary, and runs render_async()
// requests on one worker thread.
#include "skyglass/engine.hpp"

#include "engine/api/frame_request.hpp"
#include "engine/api/half.hpp"
#include "engine/api/lens.hpp"
#include "engine/core/context.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/validation.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/scene_file.hpp"
#include "engine/scene/visibility.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <thread>

namespace skyglass {
namespace {

// Runs `f`, turning every exception from the layers below into skyglass::Error.
template <typename F>
auto guarded(ErrorCode fallback, const std::string& context, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error&) {
    throw;
  } catch (const core::OutOfBudget& e) {
    throw Error(ErrorCode::OutOfMemory, context + e.what());
  } catch (const core::ValidationFailure& e) {
    throw Error(ErrorCode::Validation, context + e.what());
  } catch (const core::VulkanError& e) {
    throw Error(ErrorCode::Device, context + e.what());
  } catch (const scene::SceneError& e) {
    throw Error(ErrorCode::InvalidScene, context + e.what());
  } catch (const std::invalid_argument& e) {
    throw Error(fallback == ErrorCode::Internal ? ErrorCode::InvalidRequest : fallback, context + e.what());
  } catch (const std::bad_alloc&) {
    throw Error(ErrorCode::Device, context + "out of host memory");
  } catch (const std::exception& e) {
    throw Error(fallback, context + e.what());
  }
}

bool has_extension(const std::filesystem::path& p, std::initializer_list<const char*> exts) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return std::any_of(exts.begin(), exts.end(), [&](const char* x) { return e == x; });
}

scene::SceneFile read_scene(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(ErrorCode::InvalidScene, path.string() + ": no such file (give a .gltf, .glb or scene .json path)");
  if (has_extension(path, {".json"})) return scene::load_scene_file(path);
  if (!has_extension(path, {".gltf", ".glb"}))
    throw Error(ErrorCode::InvalidScene, path.string() + ": unknown scene type '" + path.extension().string() +
                                             "'; Skyglass loads .gltf, .glb and scene files (.json)");
  scene::SceneFile f;
  f.source = path.string();
  f.scene = scene::load_gltf(path);
  f.objects = scene::objects_of(f.scene);
  return f;
}

core::ContextOptions context_options(const EngineOptions& o) {
  core::ContextOptions c;
  c.validation = o.validation;
  c.sync_validation = true;
  c.fatal_validation = o.validation && o.validation_fatal;
  c.device_name = o.device;
  c.pipeline_cache_path = o.pipeline_cache_path;
  c.memory_budget_bytes = o.memory_budget_bytes;
  c.verbose = o.verbose;
  return c;
}

// The options that pick and set up the device: fixed for an Engine's life.
// Returns the name of the first that differs between `a` and `b`, or null.
const char* device_option_changed(const EngineOptions& a, const EngineOptions& b) {
  if (a.device != b.device) return "device";
  if (a.validation != b.validation) return "validation";
  if (a.validation_fatal != b.validation_fatal) return "validation_fatal";
  if (a.pipeline_cache_path != b.pipeline_cache_path) return "pipeline_cache_path";
  if (a.memory_budget_bytes != b.memory_budget_bytes) return "memory_budget_bytes";
  return nullptr;
}

// The scene file's views, the glTF cameras, else one framing of the bounds.
std::vector<SceneView> views_of(const scene::SceneFile& f, float aspect) {
  std::vector<SceneView> out;
  const auto add = [&](std::string name, SceneView::Source source, const scene::Camera& c) {
    out.push_back(SceneView{std::move(name), source, api::pose_of(c.world), c.yfov, c.znear, c.zfar});
  };
  for (const scene::NamedView& v : f.views) add(v.name, SceneView::Source::SceneFile, v.camera);
  for (size_t i = 0; i < f.scene.cameras.size(); ++i) {
    const scene::Camera& c = f.scene.cameras[i];
    add(c.name.empty() ? "camera " + std::to_string(i) : c.name, SceneView::Source::GltfCamera, c);
  }
  if (out.empty()) add("overview", SceneView::Source::Framing, scene::frame_bounds(f.scene.bounds, 0.8f, aspect));
  return out;
}

}  // namespace

EngineOptions EngineOptions::from_environment() {
  EngineOptions o;
  if (const char* d = std::getenv("SKYGLASS_DEVICE")) o.device = d;
  o.validation = core::env_true("SKYGLASS_VALIDATION");
  o.validation_fatal = o.validation;
  if (const char* c = std::getenv("SKYGLASS_PIPELINE_CACHE")) o.pipeline_cache_path = c;
  o.memory_budget_bytes = guarded(ErrorCode::InvalidOptions, "", [] { return core::memory_budget_from_environment(); });
  const passes::atmosphere::LutCacheOptions luts =
      guarded(ErrorCode::InvalidOptions, "", [] { return passes::atmosphere::lut_cache_options(); });
  o.lut_cache_dir = luts.directory.string();
  o.lut_cache_max_bytes = luts.max_bytes;
  return o;
}

struct Engine::Impl {
  explicit Impl(const EngineOptions& o) : options(o), config(api::config_of(o)) {
    guarded(ErrorCode::Device, "cannot start Skyglass: ", [&] {
      context = std::make_unique<core::Context>(context_options(o));
      renderer = std::make_unique<renderer::Renderer>(*context);
      if (!o.lut_cache_dir.empty()) renderer->set_lut_cache({o.lut_cache_dir, o.lut_cache_max_bytes});
    });
  }

  ~Impl() {
    {
      std::unique_lock lock(queue_mutex);
      stopping = true;
    }
    queue_cv.notify_all();
    if (worker.joinable()) worker.join();
    renderer.reset();  // before the context it was made with
    try {
      if (context) context->save_pipeline_cache();
    } catch (const std::exception&) {
      // A cache that cannot be written costs the next start time, nothing else.
    }
  }

  bool on_worker() const { return std::this_thread::get_id() == worker_id.load(); }

  void set_options(const EngineOptions& o) {
    if (on_worker())
      throw Error(ErrorCode::InvalidRequest, "set_options() cannot be called from a render_async callback");
    if (const char* field = device_option_changed(options, o))
      throw Error(ErrorCode::InvalidOptions, std::string("EngineOptions.") + field +
                                                 " cannot change on a running Engine: create a new Engine for it");
    renderer::RenderConfig next = api::config_of(o);  // throws before anything changes
    wait_idle();
    std::lock_guard lock(render_mutex);
    if (o.lut_cache_dir != options.lut_cache_dir || o.lut_cache_max_bytes != options.lut_cache_max_bytes)
      guarded(ErrorCode::InvalidOptions, "EngineOptions.lut_cache_dir: ", [&] {
        renderer->set_lut_cache({o.lut_cache_dir, o.lut_cache_max_bytes});
      });
    options = o;
    config = std::move(next);
  }

  void load(const std::filesystem::path& path, const LoadOptions& load_options) {
    if (on_worker())
      throw Error(ErrorCode::InvalidRequest, "load_scene() cannot be called from a render_async callback");
    wait_idle();
    // Parse first: a bad file throws here and leaves the loaded scene alone.
    auto file = std::make_unique<scene::SceneFile>(
        guarded(ErrorCode::InvalidScene, path.string() + ": ", [&] { return read_scene(path); }));
    if (load_options.opaque_only) *file = scene::without_blend_draws(std::move(*file));
    std::lock_guard lock(render_mutex);
    guarded(ErrorCode::Device, "cannot upload " + path.string() + ": ", [&] {
      try {
        renderer->load_scene(file->scene, {.max_anisotropy = options.texture_anisotropy});
      } catch (...) {
        scene_file.reset();  // the renderer dropped the old scene before the upload failed
        throw;
      }
    });
    scene_file = std::move(file);
  }

  Frame render(const FrameRequest& request) {
    const auto start = std::chrono::steady_clock::now();
    std::lock_guard lock(render_mutex);
    if (!scene_file) throw Error(ErrorCode::InvalidRequest, "render() before a scene loaded: call load_scene() first");
    // Not a structured binding: clang 14 cannot capture one in the lambda below.
    const Prepared prepared = prepare(request);
    const renderer::FrameSettings& settings = prepared.settings;
    renderer::Frame f = guarded(ErrorCode::Internal, "render: ", [&] {
      renderer::Frame rendered = renderer->render(prepared.view, settings);
      context->validation().throw_if_fatal();
      return rendered;
    });

    Frame out;
    out.width = f.width;
    out.height = f.height;
    out.radiance_units = f.radiance_units;
    out.wavelengths_nm = f.wavelengths_nm;
    const Outputs& want = request.outputs;
    if (want.linear_rgba16f) {
      out.rgba16f.resize(f.radiance.size());
      api::floats_to_halves(f.radiance, out.rgba16f);
    }
    if (want.linear_rgba32f) out.rgba32f = std::move(f.radiance);
    if (want.distance) out.distance_m = std::move(f.distance);
    if (want.tonemapped_rgba8) out.rgba8 = std::move(f.ldr);

    FrameStats& s = out.stats;
    s.frame_index = frames++;
    s.sun_direction = Vec3{settings.sun_direction.x, settings.sun_direction.y, settings.sun_direction.z};
    s.frame_ms = f.stats.frame_wall_ms;
    for (const auto& p : f.stats.passes) s.passes.push_back(PassTime{p.name, p.wall_ms, p.cpu_ms, p.record_cpu_ms});
    s.precompute_ran = f.atmosphere_tables_computed;
    s.lut_tables_from_cache = f.lut_stages_restored;
    s.lut_tables_stored = f.lut_stages_stored;
    s.fast_sky = f.fast_sky;
    s.fast_sky_far_m = f.fast_sky_far_m;
    s.opaque_draws = f.opaque_draws;
    s.opaque_draws_drawn = f.opaque_draws_drawn;
    s.culled = f.stats.culled;
    s.skipped = f.stats.skipped;
    s.transient_bytes = f.stats.transient_bytes;
    s.persistent_bytes = f.stats.persistent_bytes;
    s.device_bytes_used = context->memory().stats().used_bytes;
    s.shadow_cascades = f.shadow_cascades;
    s.has_transparency = f.has_transparency;
    if (f.has_transparency) {
      s.transparency = f.transparency.technique;
      s.transparent_fragments = f.transparency.fragments;
      s.transparent_fragments_lost = f.transparency.lost;
      s.transparency_figures.insert(f.transparency.figures.begin(), f.transparency.figures.end());
      s.transparency_bytes = f.transparency.memory_bytes;
      s.renders = f.transparency.renders;
      s.transparency_summary = f.transparency.summary;
    }
    s.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
  }

  std::string graph_dot(const FrameRequest& request) {
    std::lock_guard lock(render_mutex);
    if (!scene_file)
      throw Error(ErrorCode::InvalidRequest, "graph_dot() before a scene loaded: call load_scene() first");
    const renderer::FrameSettings settings = prepare(request).settings;
    return guarded(ErrorCode::Internal, "graph_dot: ", [&] { return renderer->graph_dot(settings); });
  }

  VisibleCounts visible_counts(const FrameRequest& request) const {
    std::lock_guard lock(render_mutex);
    if (!scene_file)
      throw Error(ErrorCode::InvalidRequest, "visible_counts() before a scene loaded: call load_scene() first");
    const scene::ViewCounts c = scene::count_visible(scene_file->scene, scene_file->objects,
                                                     api::view_of(request, options.width, options.height));
    return VisibleCounts{
        c.objects,     scene_file->objects.size(), c.draws, scene_file->scene.draws.size(), c.triangles, c.vertices,
        c.blend_draws, c.blend_triangles};
  }

  struct Prepared {
    renderer::FrameSettings settings;
    scene::ViewSetup view;
  };
  // The renderer's settings and view of `request` (render() and graph_dot()).
  // A distorted camera renders the wide pinhole view its warp needs and is then
  // resampled; the warp is cached while the lens and the output size stay the same.
  Prepared prepare(const FrameRequest& request) {
    Prepared p{renderer::FrameSettings(config, api::inputs_of(request, options, scene_file.get())), {}};
    if (request.distortion && request.distortion->model != LensModel::Pinhole) {
      if (!request.intrinsics)
        throw Error(ErrorCode::InvalidRequest,
                    "FrameRequest.distortion needs FrameRequest.intrinsics (fx, fy, cx, cy)");
      const api::LensWarp& warp = lens_warp(*request.intrinsics, *request.distortion);
      FrameRequest pinhole = request;
      pinhole.intrinsics = warp.source;
      p.view = api::view_of(pinhole, warp.source_width, warp.source_height);
      p.settings.lens_warp = renderer::FrameSettings::LensWarp{warp.source_width, warp.source_height, warp.map};
    } else {
      p.view = api::view_of(request, options.width, options.height);
    }
    return p;
  }

  const api::LensWarp& lens_warp(const Intrinsics& k, const Distortion& d) {
    // The output size is part of the key: set_options() may change it.
    const std::array<double, 13> key{k.fx, k.fy, k.cx,  k.cy,  double(int(d.model)), d.k1,          d.k2,
                                     d.k3, d.k4, d.p1, d.p2, double(options.width), double(options.height)};
    for (const double x : key)
      if (!std::isfinite(x))
        throw Error(ErrorCode::InvalidRequest, "FrameRequest.intrinsics and distortion must be finite");
    if (!(k.fx > 0.0 && k.fy > 0.0))
      throw Error(ErrorCode::InvalidRequest, "FrameRequest.intrinsics: fx and fy must be > 0");
    if (!cached_warp || warp_key != key) {
      cached_warp = api::make_lens_warp(k, d, options.width, options.height);
      warp_key = key;
    }
    return *cached_warp;
  }

  void submit(const FrameRequest& request, FrameCallback callback) {
    {
      std::lock_guard lock(queue_mutex);
      if (!worker.joinable()) worker = std::thread([this] { run_worker(); });
      queue.push_back({request, std::move(callback)});
      ++pending;
    }
    queue_cv.notify_all();
  }

  void run_worker() {
    worker_id.store(std::this_thread::get_id());
    for (;;) {
      Job job;
      {
        std::unique_lock lock(queue_mutex);
        queue_cv.wait(lock, [&] { return stopping || !queue.empty(); });
        if (queue.empty()) return;  // stopping, and every queued frame done
        job = std::move(queue.front());
        queue.pop_front();
      }
      FrameResult result;
      try {
        result.frame = render(job.request);
      } catch (const Error& e) {
        result.error = e;
      } catch (const std::exception& e) {
        result.error = Error(ErrorCode::Internal, e.what());
      }
      // A callback's exception has nowhere to go on this thread: it must not
      // take the process down, so it is dropped (documented in the header).
      try {
        if (job.callback) job.callback(std::move(result));
      } catch (...) {
      }
      {
        std::lock_guard lock(queue_mutex);
        --pending;
      }
      idle_cv.notify_all();
    }
  }

  void wait_idle() {
    if (on_worker())
      throw Error(ErrorCode::InvalidRequest, "wait_idle() cannot be called from a render_async callback");
    std::unique_lock lock(queue_mutex);
    idle_cv.wait(lock, [&] { return pending == 0; });
  }

  struct Job {
    FrameRequest request;
    FrameCallback callback;
  };

  EngineOptions options;
  renderer::RenderConfig config;  // of `options`, checked
  std::unique_ptr<core::Context> context;
  std::unique_ptr<renderer::Renderer> renderer;
  std::unique_ptr<scene::SceneFile> scene_file;  // null: no scene loaded
  uint64_t frames = 0;
  std::optional<api::LensWarp> cached_warp;  // the last distorted camera's warp
  std::array<double, 13> warp_key{};

  mutable std::mutex render_mutex;  // serializes the renderer (and scene_file)
  std::mutex queue_mutex;
  std::condition_variable queue_cv, idle_cv;
  std::deque<Job> queue;
  size_t pending = 0;  // queued or rendering, callback not yet returned
  bool stopping = false;
  std::thread worker;
  std::atomic<std::thread::id> worker_id{};  // default id (no thread) until the worker starts
};

Engine::Engine(const EngineOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Engine::~Engine() = default;

void Engine::load_scene(const std::filesystem::path& path, const LoadOptions& load) {
  impl_->load(path, load);
}

void Engine::set_options(const EngineOptions& options) {
  impl_->set_options(options);
}

std::optional<Bounds> Engine::scene_bounds() const {
  std::lock_guard lock(impl_->render_mutex);
  if (!impl_->scene_file || impl_->scene_file->scene.bounds.empty()) return std::nullopt;
  const scene::Aabb& b = impl_->scene_file->scene.bounds;
  return Bounds{Vec3{b.min.x, b.min.y, b.min.z}, Vec3{b.max.x, b.max.y, b.max.z}};
}

VisibleCounts Engine::visible_counts(const FrameRequest& request) const {
  return impl_->visible_counts(request);
}

std::string Engine::graph_dot(const FrameRequest& request) {
  return impl_->graph_dot(request);
}

bool Engine::has_scene() const {
  std::lock_guard lock(impl_->render_mutex);
  return impl_->scene_file != nullptr;
}

std::vector<SceneView> Engine::views() const {
  std::lock_guard lock(impl_->render_mutex);
  if (!impl_->scene_file) return {};
  return views_of(*impl_->scene_file, float(impl_->options.width) / float(impl_->options.height));
}

Frame Engine::render(const FrameRequest& request) {
  return impl_->render(request);
}

void Engine::render_async(const FrameRequest& request, FrameCallback callback) {
  impl_->submit(request, std::move(callback));
}

void Engine::wait_idle() {
  impl_->wait_idle();
}

const EngineOptions& Engine::options() const {
  return impl_->options;
}

std::string Engine::device_name() const {
  return impl_->context->info().name;
}

DeviceInfo Engine::device() const {
  const core::DeviceInfo& i = impl_->context->info();
  return DeviceInfo{i.name, i.driver_name + " " + i.driver_info, i.api_version, i.is_software};
}

}  // namespace skyglass
