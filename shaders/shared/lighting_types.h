// Uniforms of the atmospheric lighting pass, shared by C++ and GLSL (same
// conventions as gpu_types.h: vec4 members only).
#ifndef SKYGLASS_LIGHTING_TYPES_H
#define SKYGLASS_LIGHTING_TYPES_H

struct AtmosphericLightingUniforms {
  vec4 sun_direction;  // xyz: unit vector towards the sun (world, +Y up); w: cos(sun angular radius)
  vec4 camera_km;      // xyz: camera position, planet-centred km (world axes); w: camera altitude in m
  vec4 params;         // x: 1 = draw the sun disc, y: 1 = limb darkening, z: fast sky path froxel range in m
                       // (0 on the full path; shaders/atmosphere/aerial_perspective.glsl), w: unused
};

#endif
