// Descriptor bindings (set 0) of the shaders that draw scene geometry and light
// surfaces, named once for GLSL, `layout(set = 0, binding = NAME)`, and for C++,
// the pipeline layouts and descriptor writes in passes/, so no number is written
// twice. Plain macros (like transparency_types.h's counters): a GLSL layout
// qualifier takes them as they are.
//
// Each shader family has its own numbering: the same table can sit at different
// bindings in different families (the transmittance LUT is 8 in the deferred
// atmospheric lighting, 9 in the transparent surfaces and the inferred lighting).
#ifndef SKYGLASS_BINDINGS_H
#define SKYGLASS_BINDINGS_H

// Scene draws through gbuffer.vert: the G-buffer (gbuffer.frag) and the transparent
// surfaces (transparency/transparent_surface.glsl) share these.
#define SCENE_BINDING_CAMERA 0     // CameraUniforms (uniform; vertex and fragment)
#define SCENE_BINDING_MATERIALS 1  // MaterialData[] (storage; UV transforms in the vertex stage)
#define SCENE_BINDING_TEXTURES 2   // material textures: SCENE_BINDING_TEXTURES + MATERIAL_SLOT_*

// Plain deferred lighting (deferred_lighting.frag; passes/deferred_lighting_pass.cpp).
#define DEFERRED_LIGHTING_BINDING_CAMERA 0    // CameraUniforms (uniform)
#define DEFERRED_LIGHTING_BINDING_LIGHTING 1  // PlainLightingUniforms (uniform)
#define DEFERRED_LIGHTING_BINDING_ALBEDO 2    // G-buffer targets from here on
#define DEFERRED_LIGHTING_BINDING_NORMAL 3
#define DEFERRED_LIGHTING_BINDING_MATERIAL 4
#define DEFERRED_LIGHTING_BINDING_DEPTH 5
#define DEFERRED_LIGHTING_BINDING_EMISSIVE 6

// Deferred atmospheric lighting (atmospheric_lighting.frag; passes/atmospheric_lighting_pass.cpp).
#define ATMOSPHERIC_LIGHTING_BINDING_CAMERA 0      // CameraUniforms (uniform)
#define ATMOSPHERIC_LIGHTING_BINDING_LIGHTING 1    // AtmosphericLightingUniforms (storage, atmosphere/frame_blocks.glsl)
#define ATMOSPHERIC_LIGHTING_BINDING_ATMOSPHERE 2  // AtmosphereUniforms (storage, atmosphere/frame_blocks.glsl)
#define ATMOSPHERIC_LIGHTING_BINDING_ALBEDO 3      // G-buffer targets from here on
#define ATMOSPHERIC_LIGHTING_BINDING_NORMAL 4
#define ATMOSPHERIC_LIGHTING_BINDING_MATERIAL 5
#define ATMOSPHERIC_LIGHTING_BINDING_DEPTH 6
#define ATMOSPHERIC_LIGHTING_BINDING_EMISSIVE 7
#define ATMOSPHERIC_LIGHTING_BINDING_TRANSMITTANCE 8  // the precomputed tables from here on
#define ATMOSPHERIC_LIGHTING_BINDING_SCATTERING 9
#define ATMOSPHERIC_LIGHTING_BINDING_SINGLE_MIE 10
#define ATMOSPHERIC_LIGHTING_BINDING_IRRADIANCE 11
#define ATMOSPHERIC_LIGHTING_BINDING_SKY_VIEW 12  // fast sky path only, from here on
#define ATMOSPHERIC_LIGHTING_BINDING_AERIAL_INSCATTER 13
#define ATMOSPHERIC_LIGHTING_BINDING_AERIAL_TRANSMITTANCE 14

// Transparent surfaces, every technique's geometry pass (transparency/transparent_surface.glsl;
// passes/transparency/transparent_geometry.cpp), after the SCENE_BINDING_* ones.
#define TRANSPARENT_BINDING_LIGHTING 7    // PlainLightingUniforms (uniform) or AtmosphericLightingUniforms (storage)
#define TRANSPARENT_BINDING_ATMOSPHERE 8  // atmosphere only, from here on: AtmosphereUniforms (storage)
#define TRANSPARENT_BINDING_TRANSMITTANCE 9
// The fast sky path binds the froxels where the full path binds the scattering tables.
#define TRANSPARENT_BINDING_SCATTERING 10        // full sky path
#define TRANSPARENT_BINDING_AERIAL_INSCATTER 10  // fast sky path
#define TRANSPARENT_BINDING_SINGLE_MIE 11            // full sky path
#define TRANSPARENT_BINDING_AERIAL_TRANSMITTANCE 11  // fast sky path
#define TRANSPARENT_BINDING_IRRADIANCE 12
#define TRANSPARENT_BINDING_FIRST_EXTRA 13  // and up: the technique's own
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
// passes/transparency/inferred_transparency.cpp).
#define INFERRED_LIGHTING_BINDING_CAMERA 0    // CameraUniforms (uniform)
#define INFERRED_LIGHTING_BINDING_LIGHTING 1  // PlainLightingUniforms (uniform) or AtmosphericLightingUniforms (storage)
#define INFERRED_LIGHTING_BINDING_ALBEDO 2    // the inferred G-buffer from here on
#define INFERRED_LIGHTING_BINDING_NORMAL 3
#define INFERRED_LIGHTING_BINDING_MATERIAL 4
#define INFERRED_LIGHTING_BINDING_EMISSIVE 5
#define INFERRED_LIGHTING_BINDING_DSF 6
#define INFERRED_LIGHTING_BINDING_DEPTH 7       // the downsampled opaque depth
#define INFERRED_LIGHTING_BINDING_ATMOSPHERE 8  // atmosphere only, from here on: AtmosphereUniforms (storage)
#define INFERRED_LIGHTING_BINDING_TRANSMITTANCE 9
#define INFERRED_LIGHTING_BINDING_SCATTERING 10
#define INFERRED_LIGHTING_BINDING_SINGLE_MIE 11
#define INFERRED_LIGHTING_BINDING_IRRADIANCE 12

#endif
