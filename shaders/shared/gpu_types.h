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
  // clip -> world offset from the camera (the view's rotation only, inverted in
  // double precision): pixel ray directions that stay exact far from the world
  // origin, where unprojecting through inverse_view_projection cancels digits.
  mat4 inverse_view_projection_from_camera;
};

// Per-draw constants (push constants, 128 bytes: the guaranteed minimum).
struct DrawConstants {
  mat4 world;         // object -> world
  vec4 normal_row0;   // rows of the inverse-transpose of world's upper 3x3
  vec4 normal_row1;
  vec4 normal_row2;
  uvec4 material;     // x: material index, y: draw index (transparency tie-breaks), z: the pass's per-draw word
};

// Texture slots of a material: bit i of MaterialData.flags.x / .z and the
// push-descriptor binding k_first_material_texture_binding + i of the G-buffer pass.
#define MATERIAL_SLOT_BASE_COLOR 0
#define MATERIAL_SLOT_METALLIC_ROUGHNESS 1
#define MATERIAL_SLOT_NORMAL 2
#define MATERIAL_SLOT_OCCLUSION 3
#define MATERIAL_SLOT_EMISSIVE 4
#define MATERIAL_SLOT_COUNT 5

// One glTF metallic-roughness material (storage buffer).
struct MaterialData {
  vec4 base_color_factor;  // linear RGBA
  vec4 emissive_factor;    // rgb: linear emissive factor already times KHR_materials_emissive_strength; a unused
  vec4 params;             // x metallic, y roughness, z alpha cutoff, w alpha mode (0 opaque, 1 mask, 2 blend)
  uvec4 flags;             // x: bit per slot with a texture, y: double sided, z: bit per slot reading TEXCOORD_1,
                           // w: 1 = KHR_materials_unlit
  vec4 params2;            // x normal scale, y occlusion strength, z transmission, w MASK cutoff kept by a BLEND
                           // (transmission) material, 0 = none
  // KHR_texture_transform per slot: rows 2*slot and 2*slot+1 (xyz) of the 2x3
  // affine matrix, uv' = (dot(row0, (uv, 1)), dot(row1, (uv, 1))).
  vec4 uv_transform[2 * MATERIAL_SLOT_COUNT];
};

// Plain deferred lighting (the baseline that the atmosphere's cost is measured against).
struct PlainLightingUniforms {
  vec4 sun_direction;      // xyz: unit vector towards the sun (world)
  vec4 sun_illuminance;    // rgb: illuminance on a surface facing the sun
  vec4 ambient;            // rgb: constant ambient irradiance / pi, applied to albedo
  vec4 sky_color;          // rgb: radiance of background pixels
};

struct TonemapConstants {
  vec4 channel_scale;  // rgb: per-channel factor from the lighting's units to photometric linear RGB
};

// Exposure pass (shaders/exposure.comp).
struct ExposureConstants {
  vec4 params;         // x: 0 manual, 1 auto; y: manual EV100 (or plain multiplier, see w); z: auto compensation (EV); w: 1 = y is a raw multiplier
  vec4 channel_scale;  // rgb: same as TonemapConstants
};

#endif
