// Embedding Skyglass: render one frame of a scene and print its centre pixel.
#include <skyglass/engine.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  try {
    skyglass::EngineOptions options = skyglass::EngineOptions::from_environment();
    options.width = 320;
    options.height = 180;
    skyglass::Engine engine(options);
    engine.load_scene(argv[1]);  // .gltf, .glb or a scene file

    skyglass::FrameRequest request;
    request.pose = skyglass::CameraPose::look_at({2.0, 1.5, 3.0}, {0.0, 0.0, 0.0});
    request.solar_time = skyglass::SolarTime{"2024-06-21T12:00:00+02:00", 48.14, 11.58};
    const skyglass::Frame frame = engine.render(request);
    const float* centre = &frame.rgba32f[(frame.height / 2 * frame.width + frame.width / 2) * 4];
    std::printf("%s: centre %g %g %g in %.1f ms\n", engine.device_name().c_str(), centre[0], centre[1], centre[2],
                frame.stats.total_ms);
  } catch (const skyglass::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
