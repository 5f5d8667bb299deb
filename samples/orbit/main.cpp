// Sample: embed the renderer in a loop, as a test rig does. Loads a glTF file,
// moves the camera around it and the sun across the sky, and writes one PNG per
// frame. Usage: skyglass_sample_orbit SCENE.glb OUT_DIR [FRAMES]
#include "engine/core/context.hpp"
#include "engine/io/atomic_write.hpp"
#include "engine/io/exr.hpp"
#include "engine/io/io_error.hpp"
#include "engine/io/png.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/view.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  using namespace skyglass;
  if (argc < 3) {
    std::cerr << "usage: skyglass_sample_orbit SCENE.glb OUT_DIR [FRAMES]\n";
    return 2;
  }
  try {
    const int frames = argc > 3 ? std::max(1, std::stoi(argv[3])) : 8;
    const scene::Scene s = scene::load_gltf(argv[1]);
    core::Context ctx(core::ContextOptions::from_environment());
    renderer::Renderer r(ctx);
    r.set_lut_cache(passes::atmosphere::lut_cache_options());  // SKYGLASS_LUT_CACHE, docs/lut-cache.md
    r.load_scene(s);
    renderer::FrameSettings settings;
    settings.width = 640;
    settings.height = 360;
    const scene::Camera framed = scene::frame_bounds(s.bounds, 0.8f, 640.0f / 360.0f);
    const glm::vec3 center = s.bounds.center();
    const glm::vec3 offset = glm::vec3(framed.world[3]) - center;
    for (int i = 0; i < frames; ++i) {
      const float angle = 6.2831853f * float(i) / float(frames);
      scene::Camera cam = framed;
      const glm::vec3 eye = center + glm::vec3(glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 1, 0)) * glm::vec4(offset, 0.0f));
      cam.world = glm::inverse(glm::lookAt(eye, center, glm::vec3(0, 1, 0)));
      settings.sun_direction = glm::normalize(glm::vec3(std::cos(angle), 0.6f, std::sin(angle)));
      const renderer::Frame f = r.render(scene::camera_view(cam, 640.0f / 360.0f), settings);
      char name[64];
      std::snprintf(name, sizeof name, "/frame_%03d.png", i);
      io::write_png(std::string(argv[2]) + name, f.width, f.height, f.ldr);
      std::cout << "frame " << i << ": " << f.stats.frame_wall_ms << " ms\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "skyglass_sample_orbit: error: " << e.what() << "\n";
    return 1;
  }
}
