// Descriptor bindings (set 0) of the shaders that draw scene geometry and light
// surfaces, named once for GLSL, `layout(set = 0, binding = NAME)`, and for C++,
// the pipeline layouts and descriptor writes in passes/, so no number is written
// twice. Plain macros (like transparency_types.h's counters): a GLSL layout
// qualifier takes them as they are.
//
// Each shader family numbers its own resources; the lighting environment's
// inputs have one number everywhere (LIGHTING_ENV_BINDING_*).
#ifndef SKYGLASS_BINDINGS_H
#define SKYGLASS_BINDINGS_H

// Scene draws through gbuffer.vert: the G-buffer (gbuffer.frag) and the transparent
// surfaces (transparency/transparent_surface.glsl) share these.
#define SCENE_BINDING_CAMERA 0     // CameraUniforms (uniform; vertex and fragment)
#define SCENE_BINDING_MATERIALS 1  // MaterialData[] (storage; UV transforms in the vertex stage)
#define SCENE_BINDING_TEXTURES 2   // material textures: SCENE_BINDING_TEXTURES + MATERIAL_SLOT_*

// The lighting environment: every input that lights a surface, at the same
// binding in every node that lights one (opaque lighting, every transparency
// technique's geometry, inferred lighting). shaders/common/lighting_environment.glsl
// declares them for GLSL, passes/lighting_environment.cpp lists and writes them
// for C++ (LightingLayout). A node's own bindings stay below
// LIGHTING_ENV_FIRST_BINDING.
#define LIGHTING_ENV_FIRST_BINDING 24
#define LIGHTING_ENV_BINDING_LIGHTING 24    // PlainLightingUniforms (uniform) or AtmosphericLightingUniforms (storage)
#define LIGHTING_ENV_BINDING_ATMOSPHERE 25  // atmosphere only, from here on: AtmosphereUniforms (storage)
#define LIGHTING_ENV_BINDING_TRANSMITTANCE 26  // the precomputed tables
#define LIGHTING_ENV_BINDING_SCATTERING 27
#define LIGHTING_ENV_BINDING_SINGLE_MIE 28
#define LIGHTING_ENV_BINDING_IRRADIANCE 29
#define LIGHTING_ENV_BINDING_SKY_VIEW 30  // fast sky path only, from here on
#define LIGHTING_ENV_BINDING_AERIAL_INSCATTER 31
#define LIGHTING_ENV_BINDING_AERIAL_TRANSMITTANCE 32
// Every lighting mode, from here on: the sun's shadow (ShadowUniforms, uniform), and the
// cascade atlas through a comparison sampler (filtering) and a plain one (PCSS blocker search).
#define LIGHTING_ENV_BINDING_SHADOW 33
#define LIGHTING_ENV_BINDING_SHADOW_MAP 34
#define LIGHTING_ENV_BINDING_SHADOW_DEPTH 35

// Deferred opaque lighting, plain and atmospheric (deferred_lighting.frag,
// atmospheric_lighting.frag; passes/plain_lighting_node.cpp,
// passes/atmospheric_lighting_node.cpp), besides the lighting environment.
#define OPAQUE_LIGHTING_BINDING_CAMERA 0  // CameraUniforms (uniform)
#define OPAQUE_LIGHTING_BINDING_ALBEDO 1  // G-buffer targets from here on
#define OPAQUE_LIGHTING_BINDING_NORMAL 2
#define OPAQUE_LIGHTING_BINDING_MATERIAL 3
#define OPAQUE_LIGHTING_BINDING_DEPTH 4
#define OPAQUE_LIGHTING_BINDING_EMISSIVE 5

// Transparent surfaces, every technique's geometry pass (transparency/transparent_surface.glsl;
// passes/transparency/transparent_geometry.cpp): the SCENE_BINDING_* ones, the
// lighting environment, and from here on the technique's own.
#define TRANSPARENT_BINDING_FIRST_EXTRA 7
// The linked-list and reference techniques' insert pass (transparency/transparent_list_insert.frag).
#define LIST_INSERT_BINDING_UNIFORMS (TRANSPARENT_BINDING_FIRST_EXTRA + 0)  // ListUniforms (uniform)
#define LIST_INSERT_BINDING_HEADS (TRANSPARENT_BINDING_FIRST_EXTRA + 1)     // storage
#define LIST_INSERT_BINDING_COUNTERS (TRANSPARENT_BINDING_FIRST_EXTRA + 2)  // storage
#define LIST_INSERT_BINDING_OCCUPIED (TRANSPARENT_BINDING_FIRST_EXTRA + 3)  // storage
// Inferred lighting's material pass (transparency/inferred_material.frag).
#define INFERRED_MATERIAL_BINDING_INTERCEPT (TRANSPARENT_BINDING_FIRST_EXTRA + 0)
#define INFERRED_MATERIAL_BINDING_SLOPE (TRANSPARENT_BINDING_FIRST_EXTRA + 1)
#define INFERRED_MATERIAL_BINDING_DSF (TRANSPARENT_BINDING_FIRST_EXTRA + 2)
#define INFERRED_MATERIAL_BINDING_COUNTERS (TRANSPARENT_BINDING_FIRST_EXTRA + 3)  // storage

// Inferred lighting's lighting pass (transparency/inferred_lighting.frag;
// passes/transparency/inferred_transparency.cpp), besides the lighting environment.
#define INFERRED_LIGHTING_BINDING_CAMERA 0  // CameraUniforms (uniform)
#define INFERRED_LIGHTING_BINDING_ALBEDO 1  // the inferred G-buffer from here on
#define INFERRED_LIGHTING_BINDING_NORMAL 2
#define INFERRED_LIGHTING_BINDING_MATERIAL 3
#define INFERRED_LIGHTING_BINDING_EMISSIVE 4
#define INFERRED_LIGHTING_BINDING_DSF 5
#define INFERRED_LIGHTING_BINDING_DEPTH 6  // the downsampled opaque depth

// The sun's shadow map (shadow_caster.vert/.frag; passes/shadow_map_node.cpp): the
// cascades' uniforms and the scene's materials and base colour texture (MASK cut-outs).
#define SHADOW_CASTER_BINDING_SHADOW 0     // ShadowUniforms (uniform)
#define SHADOW_CASTER_BINDING_MATERIALS 1  // MaterialData[] (storage)
#define SHADOW_CASTER_BINDING_BASE_COLOR 2

// Exposure (exposure.comp; passes/exposure_node.cpp) and tone mapping
// (tonemap.frag; passes/tonemap_node.cpp) share the exposure buffer.
#define EXPOSURE_BINDING_HDR 0       // linear HDR radiance (sampled)
#define EXPOSURE_BINDING_EXPOSURE 1  // vec4 exposure (storage): x multiplier, y EV100
#define TONEMAP_BINDING_HDR 0
#define TONEMAP_BINDING_EXPOSURE 1

// Lens warp (lens_warp.comp; passes/lens_warp_node.cpp).
#define LENS_WARP_BINDING_SOURCE_RADIANCE 0  // storage images and the map (storage buffer)
#define LENS_WARP_BINDING_SOURCE_DISTANCE 1
#define LENS_WARP_BINDING_MAP 2
#define LENS_WARP_BINDING_RADIANCE 3
#define LENS_WARP_BINDING_DISTANCE 4

// The linked-list and reference resolves (transparency/list_nodes.glsl;
// passes/transparency/list_transparency.cpp).
#define LIST_RESOLVE_BINDING_UNIFORMS 0  // ListUniforms (uniform)
#define LIST_RESOLVE_BINDING_HEADS 1     // storage
#define LIST_RESOLVE_BINDING_COUNTERS 2  // storage
#define LIST_RESOLVE_BINDING_RADIANCE 3  // storage image, composited in place
#define LIST_RESOLVE_BINDING_OCCUPIED 4  // storage

// WBOIT's composite (transparency/transparent_wboit_composite.frag;
// passes/transparency/wboit_transparency.cpp).
#define WBOIT_COMPOSITE_BINDING_ACCUMULATION 0
#define WBOIT_COMPOSITE_BINDING_REVEALAGE 1

// Inferred lighting's depth downsample (transparency/inferred_depth.frag).
#define INFERRED_DEPTH_BINDING_OPAQUE_DEPTH 0

// The fast sky path's visibility proof (atmosphere/atmosphere_sky_visibility.comp;
// passes/atmosphere/sky_visibility_node.cpp).
#define SKY_VISIBILITY_BINDING_DEPTH 0      // G-buffer depth (sampled)
#define SKY_VISIBILITY_BINDING_PREDICATE 1  // uint sky_visible (storage)

// The atmosphere precomputation nodes (shaders/atmosphere/atmosphere_*.comp;
// passes/atmosphere/*_node.cpp, whose layouts make_layout() builds from these).
// Binding 0 of every one is the AtmosphereUniforms block (atmosphere_common.glsl).
#define ATMOSPHERE_NODE_BINDING_UNIFORMS 0
#define ATMOSPHERE_TRANSMITTANCE_BINDING_OUT 1
#define ATMOSPHERE_DIRECT_IRRADIANCE_BINDING_TRANSMITTANCE 1
#define ATMOSPHERE_DIRECT_IRRADIANCE_BINDING_OUT 2
#define ATMOSPHERE_SINGLE_SCATTERING_BINDING_TRANSMITTANCE 1
#define ATMOSPHERE_SINGLE_SCATTERING_BINDING_RAYLEIGH 2
#define ATMOSPHERE_SINGLE_SCATTERING_BINDING_MIE 3
#define ATMOSPHERE_SCATTERING_DENSITY_BINDING_TRANSMITTANCE 1
#define ATMOSPHERE_SCATTERING_DENSITY_BINDING_SINGLE_RAYLEIGH 2
#define ATMOSPHERE_SCATTERING_DENSITY_BINDING_SINGLE_MIE 3
#define ATMOSPHERE_SCATTERING_DENSITY_BINDING_MULTIPLE 4
#define ATMOSPHERE_SCATTERING_DENSITY_BINDING_IRRADIANCE 5
#define ATMOSPHERE_SCATTERING_DENSITY_BINDING_OUT 6
#define ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_SINGLE_RAYLEIGH 1
#define ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_SINGLE_MIE 2
#define ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_MULTIPLE 3
#define ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_DELTA 4
#define ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_IRRADIANCE 5
#define ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_TRANSMITTANCE 1
#define ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_DENSITY 2
#define ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_DELTA 3
#define ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_SCATTERING 4
#define ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_SINGLE_RAYLEIGH 5
#define ATMOSPHERE_ORDER_CONTRIBUTION_BINDING_DELTA 1
#define ATMOSPHERE_ORDER_CONTRIBUTION_BINDING_SCATTERING 2
#define ATMOSPHERE_ORDER_CONTRIBUTION_BINDING_RESULT 3
#define ATMOSPHERE_QUERY_BINDING_TRANSMITTANCE 1
#define ATMOSPHERE_QUERY_BINDING_SCATTERING 2
#define ATMOSPHERE_QUERY_BINDING_SINGLE_MIE 3
#define ATMOSPHERE_QUERY_BINDING_IRRADIANCE 4
#define ATMOSPHERE_QUERY_BINDING_QUERIES 5
#define ATMOSPHERE_QUERY_BINDING_RESULTS 6
#define ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_BAND_SCATTERING 1
#define ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_BAND_SINGLE_MIE 2
#define ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SUM_SCATTERING 3
#define ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SUM_SINGLE_MIE 4
#define ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SCATTERING 5
#define ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SINGLE_MIE 6
#define ATMOSPHERE_SPECTRAL_IRRADIANCE_BINDING_BAND_IRRADIANCE 1
#define ATMOSPHERE_SPECTRAL_IRRADIANCE_BINDING_IRRADIANCE 2

// The fast sky path's two table nodes (atmosphere_sky_view.comp,
// atmosphere_aerial_perspective.comp; passes/atmosphere/fast_sky_table_inputs.hpp):
// the shared inputs first, then each node's own.
#define FAST_SKY_TABLE_BINDING_ATMOSPHERE 0  // AtmosphereUniforms (storage, atmosphere/frame_blocks.glsl)
#define FAST_SKY_TABLE_BINDING_LIGHTING 1    // AtmosphericLightingUniforms (storage)
#define FAST_SKY_TABLE_BINDING_TRANSMITTANCE 2
#define FAST_SKY_TABLE_BINDING_SCATTERING 3
#define FAST_SKY_TABLE_BINDING_SINGLE_MIE 4
#define FAST_SKY_TABLE_BINDING_IRRADIANCE 5  // the sky view only
#define SKY_VIEW_BINDING_OUT 6
#define AERIAL_PERSPECTIVE_BINDING_CAMERA 5  // CameraUniforms (uniform)
#define AERIAL_PERSPECTIVE_BINDING_INSCATTER 6
#define AERIAL_PERSPECTIVE_BINDING_TRANSMITTANCE 7

#endif
