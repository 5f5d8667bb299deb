#include "passes/shadow_cascades.hpp"

#include <algorithm>
#include <cmath>

namespace skyglass::passes {
namespace {

std::array<glm::vec3, 8> box_corners(const scene::Aabb& b) {
  std::array<glm::vec3, 8> c;
  for (int i = 0; i < 8; ++i)
    c[i] = glm::vec3((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
  return c;
}

// The light's axes: `right` and `up` span the cascade squares, `along` points from the sun.
struct LightAxes {
  glm::vec3 right, up, along;
};

LightAxes light_axes(const glm::vec3& to_sun) {
  const glm::vec3 along = -to_sun;
  // Any up that is not parallel to the sun ray: fixed per sun direction, so the
  // texel grid does not turn with the camera.
  const glm::vec3 hint = std::abs(to_sun.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
  const glm::vec3 right = glm::normalize(glm::cross(hint, along));
  return {right, glm::cross(along, right), along};
}

}  // namespace

uint32_t ShadowCascades::drawn_count() const {
  return uint32_t(std::count(drawn.begin(), drawn.end(), true));
}

std::array<float, SHADOW_MAX_CASCADES + 1> cascade_splits(const ShadowSettings& s) {
  std::array<float, SHADOW_MAX_CASCADES + 1> d{};
  const float n = s.near_m, f = s.max_distance_m;
  const uint32_t count = std::clamp<uint32_t>(s.cascades, 1, SHADOW_MAX_CASCADES);
  for (uint32_t i = 0; i <= count; ++i) {
    const float t = float(i) / float(count);
    d[i] = s.split_lambda * n * std::pow(f / n, t) + (1.0f - s.split_lambda) * (n + (f - n) * t);
  }
  d[count] = f;  // exactly, whatever the rounding
  for (uint32_t i = count + 1; i <= SHADOW_MAX_CASCADES; ++i) d[i] = f;
  return d;
}

ShadowCascades fit_cascades(const ShadowSettings& s, const ShadowCamera& camera, const glm::vec3& to_sun,
                            const scene::Aabb& casters, float tan_sun_radius) {
  ShadowCascades out;
  out.splits = cascade_splits(s);
  gpu::ShadowUniforms& u = out.uniforms;
  const float sin_radius = tan_sun_radius / std::sqrt(1.0f + tan_sun_radius * tan_sun_radius);
  if (!s.enabled || casters.empty() || !(to_sun.y > -sin_radius)) return out;  // params.x = 0: every lookup lit
  const uint32_t count = std::clamp<uint32_t>(s.cascades, 1, SHADOW_MAX_CASCADES);
  const LightAxes axes = light_axes(to_sun);
  const std::array<glm::vec3, 8> scene_corners = box_corners(casters);

  // The scene's extent along the view and along the sun ray.
  float scene_near = INFINITY, scene_far = -INFINITY, depth_min = INFINITY, depth_max = -INFINITY;
  for (const glm::vec3& c : scene_corners) {
    const float along_view = glm::dot(c - camera.position, camera.forward);
    scene_near = std::min(scene_near, along_view);
    scene_far = std::max(scene_far, along_view);
    depth_min = std::min(depth_min, glm::dot(c, axes.along));
    depth_max = std::max(depth_max, glm::dot(c, axes.along));
  }

  for (uint32_t i = 0; i < count; ++i) {
    const float d0 = out.splits[i], d1 = out.splits[i + 1];
    // The slice's corners and a bounding sphere fixed relative to the camera.
    glm::vec3 centre(0.0f);
    std::array<glm::vec3, 8> corners;
    for (int k = 0; k < 4; ++k) {
      corners[k] = camera.position + camera.corner_rays[k] * d0;
      corners[k + 4] = camera.position + camera.corner_rays[k] * d1;
    }
    for (const glm::vec3& c : corners) centre += c / 8.0f;
    float radius = 0.0f;
    for (const glm::vec3& c : corners) radius = std::max(radius, glm::length(c - centre));
    // Rounded up to 1/64 of a metre so that float noise cannot change the square's size.
    radius = std::ceil(radius * 64.0f) / 64.0f;
    const float texel = 2.0f * radius / float(s.resolution);
    // The square's centre on whole texels of the light's fixed grid.
    const float cx = std::floor(glm::dot(centre, axes.right) / texel) * texel;
    const float cy = std::floor(glm::dot(centre, axes.up) / texel) * texel;
    const float centre_depth = glm::dot(centre, axes.along);
    // Every caster, and the slice's sphere, inside the depth range; a margin of a
    // few texels keeps receivers at the range's ends off its clamp.
    const float z0 = std::min(depth_min, centre_depth - radius) - 4.0f * texel;
    const float z1 = std::max(depth_max, centre_depth + radius) + 4.0f * texel;
    const float range = z1 - z0;
    // world -> clip: x = (p.right - cx) / r, y = (p.up - cy) / r, z = (p.along - z0) / range.
    glm::mat4 m(0.0f);
    m[0] = glm::vec4(axes.right.x / radius, axes.up.x / radius, axes.along.x / range, 0.0f);
    m[1] = glm::vec4(axes.right.y / radius, axes.up.y / radius, axes.along.y / range, 0.0f);
    m[2] = glm::vec4(axes.right.z / radius, axes.up.z / radius, axes.along.z / range, 0.0f);
    m[3] = glm::vec4(-cx / radius, -cy / radius, -z0 / range, 1.0f);
    u.cascade_view_projection[i] = m;
    u.cascade[i] = glm::vec4(texel, range, d1, 0.0f);
    // A slice in front of the scene's nearest point or behind its farthest shows none of it.
    out.drawn[i] = d1 >= scene_near && d0 <= scene_far;
  }
  u.camera_position = glm::vec4(camera.position, 0.0f);
  u.camera_forward = glm::vec4(camera.forward, 0.0f);
  u.to_sun = glm::vec4(to_sun, 0.0f);
  u.params = glm::vec4(float(count), float(int(s.filter)), tan_sun_radius, 1.0f / float(count));
  u.bias = glm::vec4(s.normal_offset_texels, s.depth_bias_texels, s.pcf_radius_texels, s.pcss_max_radius_texels);
  if (out.drawn_count() == 0) u.params.x = 0.0f;
  return out;
}

bool caster_in_cascade(const ShadowCascades& cascades, uint32_t c, const scene::Aabb& box) {
  if (box.empty()) return false;
  const glm::mat4& m = cascades.uniforms.cascade_view_projection[c];
  glm::vec2 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : box_corners(box)) {
    const glm::vec4 clip = m * glm::vec4(p, 1.0f);
    lo = glm::min(lo, glm::vec2(clip));
    hi = glm::max(hi, glm::vec2(clip));
  }
  return hi.x >= -1.0f && lo.x <= 1.0f && hi.y >= -1.0f && lo.y <= 1.0f;
}

}  // namespace skyglass::passes
