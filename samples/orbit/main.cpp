// Sample: embed the engine in a loop, as a test rig does. Loads a glTF file,
// moves the camera around it and the sun across the sky, and writes one PNG per
// frame. Usage: skyglass_sample_orbit SCENE.glb OUT_DIR [FRAMES]
#include "engine/io/png.hpp"
#include "skyglass/engine.hpp"

#include <algorithm>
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
    EngineOptions options = EngineOptions::from_environment();
    options.width = 640;
    options.height = 360;
    options.atmosphere.enabled = false;  // plain sun + ambient: the orbit shows the model, not the sky
    Engine engine(options);
    engine.load_scene(argv[1]);
    // Circle the first view's camera around the centre of the scene's bounds.
    const SceneView start = engine.views().front();
    const Bounds b = engine.scene_bounds().value_or(Bounds{});
    const Vec3 centre{(b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2, (b.min[2] + b.max[2]) / 2};
    const double dx = start.pose.position[0] - centre[0], dz = start.pose.position[2] - centre[2];
    FrameRequest request;
    request.vertical_fov_rad = start.vertical_fov_rad;
    request.outputs = Outputs{.linear_rgba32f = false, .tonemapped_rgba8 = true};
    for (int i = 0; i < frames; ++i) {
      const double angle = 6.283185307179586 * double(i) / double(frames);
      const Vec3 eye{centre[0] + dx * std::cos(angle) + dz * std::sin(angle), start.pose.position[1],
                     centre[2] - dx * std::sin(angle) + dz * std::cos(angle)};
      request.pose = CameraPose::look_at(eye, centre);
      request.sun_direction = Vec3{std::cos(angle), 0.6, std::sin(angle)};
      const Frame f = engine.render(request);
      char name[64];
      std::snprintf(name, sizeof name, "/frame_%03d.png", i);
      io::write_png(std::string(argv[2]) + name, f.width, f.height, f.rgba8);
      std::cout << "frame " << i << ": " << f.stats.frame_ms << " ms\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "skyglass_sample_orbit: error: " << e.what() << "\n";
    return 1;
  }
}
