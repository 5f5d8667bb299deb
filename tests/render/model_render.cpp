#include "model_render.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "engine/io/png.hpp"

#include <algorithm>
#include <cstdlib>
#include <cmath>

namespace skyglass::test {

std::filesystem::path shared_model(const std::string& relative) {
  const std::filesystem::path repo = std::filesystem::path(SKYGLASS_ASSET_DIR) / "gltf" / relative;
  return std::filesystem::exists(repo) ? repo : std::filesystem::path(SKYGLASS_SHARED_ASSET_DIR) / relative;
}

ModelShot shoot(core::Context& ctx, const scene::Scene& s, const ShotOptions& o) {
  const glm::vec3 centre = s.bounds.center();
  const float radius = std::max(glm::length(s.bounds.extent()) * 0.5f, 1e-3f);
  const glm::vec3 dir = glm::normalize(o.from);
  const glm::vec3 eye = centre + dir * radius * 3.0f;
  scene::Camera cam;
  cam.world = glm::inverse(glm::lookAt(eye, centre, o.up));
  cam.znear = radius * 0.5f;
  cam.zfar = radius * 6.0f;
  const float aspect = float(o.width) / float(o.height);
  if (o.orthographic) {
    cam.orthographic = true;
    // Half extent of the bounds seen across the view direction.
    const glm::vec3 e = s.bounds.extent() * 0.5f;
    const glm::vec3 right = glm::normalize(glm::cross(-dir, o.up));
    const glm::vec3 up = glm::cross(right, -dir);
    const glm::vec3 abs_r = glm::abs(right), abs_u = glm::abs(up);
    const float half_w = glm::dot(e, abs_r), half_h = glm::dot(e, abs_u);
    cam.ymag = o.margin * std::max(half_h, half_w / aspect);
    cam.xmag = cam.ymag * aspect;
  } else {
    cam.yfov = 0.6f;
  }
  ModelShot shot;
  shot.width = o.width;
  shot.height = o.height;
  shot.view = scene::camera_view(cam, aspect);
  renderer::Renderer r(ctx);
  r.load_scene(s);
  renderer::FrameSettings settings;
  settings.width = o.width;
  settings.height = o.height;
  settings.sun_direction = glm::normalize(o.sun ? *o.sun : dir + o.up * 0.5f);
  settings.transparency = o.transparency;
  settings.gbuffer_material_variants = o.gbuffer_material_variants;
  shot.frame = r.render(shot.view, settings);
  // SKYGLASS_TEST_DUMP=DIR keeps every shot as a PNG, for looking at failures.
  if (const char* dump = std::getenv("SKYGLASS_TEST_DUMP")) {
    static int counter = 0;
    io::write_png(std::filesystem::path(dump) / ("shot" + std::to_string(counter++) + ".png"), o.width, o.height,
                  shot.frame.ldr);
  }
  return shot;
}

bool is_red(const uint8_t* p) { return p[0] > 140 && p[1] < 100 && p[2] < 100 && p[0] > 2 * p[1]; }

bool is_green(const uint8_t* p) { return p[1] > 110 && p[0] < 120 && p[2] < 120 && p[1] > p[0] + 40; }

ColourCounts count_colours(const ModelShot& shot) {
  ColourCounts c;
  const size_t pixels = size_t(shot.width) * shot.height;
  for (size_t i = 0; i < pixels; ++i) {
    if (!std::isfinite(shot.frame.distance[i])) continue;
    ++c.geometry;
    const uint8_t* p = &shot.frame.ldr[i * 4];
    c.red += is_red(p);
    c.green += is_green(p);
  }
  return c;
}

double mean_luminance(const ModelShot& shot, int x, int y, int radius) {
  double sum = 0;
  int n = 0;
  for (int yy = std::max(0, y - radius); yy <= std::min(int(shot.height) - 1, y + radius); ++yy)
    for (int xx = std::max(0, x - radius); xx <= std::min(int(shot.width) - 1, x + radius); ++xx) {
      const uint8_t* p = &shot.frame.ldr[(size_t(yy) * shot.width + size_t(xx)) * 4];
      sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      ++n;
    }
  return n ? sum / n : 0.0;
}

glm::vec2 project(const ModelShot& shot, glm::vec3 world) {
  const glm::vec4 c = shot.view.projection * shot.view.view * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(c) / c.w;  // y down already (see view.hpp)
  return (ndc * 0.5f + 0.5f) * glm::vec2(float(shot.width), float(shot.height));
}

}  // namespace skyglass::test
