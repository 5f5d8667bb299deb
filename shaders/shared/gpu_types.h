// Structs shared by C++ and GLSL: one definition, so host and shader layouts
// cannot drift apart. GLSL includes this file with #include "shared/gpu_types.h";
// C++ includes it through shaders/shared/gpu_types.hpp, which maps the GLSL
// vector types onto GLM. All members are 16-byte aligned vec4/mat4 (or packed
// into them), so std140, std430 and C++ agree without padding rules.
#ifndef SKYGLASS_GPU_TYPES_H
#define SKYGLASS_GPU_TYPES_H

// Per-view constants (uniform buffer, set 0).
struct CameraUniforms {
  mat4 view;                     // world -> view (right-handed, looks down -Z)
  mat4 projection;               // view -> Vulkan clip space (y down, depth 0..1)
  mat4 view_projection;
  mat4 inverse_view_projection;  // clip -> world, for position reconstruction
  vec4 position;                 // xyz: camera position in world metres
  vec4 viewport;                 // xy: size in pixels, zw: 1 / size
};

// Per-draw constants (push constants, 128 bytes: the guaranteed minimum).
struct DrawConstants {
  mat4 world;         // object -> world
  vec4 normal_row0;   // rows of the inverse-transpose of world's upper 3x3
  vec4 normal_row1;
  vec4 normal_row2;
  uvec4 material;     // x: material index
};

// One glTF metallic-roughness material (storage buffer).
struct MaterialData {
  vec4 base_color_factor;  // linear RGBA
  vec4 emissive_factor;    // rgb linear, a unused
  vec4 params;             // x metallic, y roughness, z alpha cutoff, w alpha mode (0 opaque, 1 mask, 2 blend)
  uvec4 flags;             // x: has base color texture, y: double sided
};

// Plain deferred lighting (the baseline that the atmosphere's cost is measured against).
struct PlainLightingUniforms {
  vec4 sun_direction;      // xyz: unit vector towards the sun (world)
  vec4 sun_illuminance;    // rgb: illuminance on a surface facing the sun
  vec4 ambient;            // rgb: constant ambient irradiance / pi, applied to albedo
  vec4 sky_color;          // rgb: radiance of background pixels
};

struct TonemapConstants {
  vec4 params;  // x: exposure multiplier
};

#endif
