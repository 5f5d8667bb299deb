// The lighting environment's resources (set 0, LIGHTING_ENV_BINDING_* of
// shared/bindings.h), declared once for every shader that lights a surface.
// The C++ side is passes/lighting_environment.hpp: a node's LightingInput set
// there and the macros here must name the same inputs. Define before including:
//   LIGHTING_ATMOSPHERE         `lighting` is AtmosphericLightingUniforms and
//                               `atmosphere` AtmosphereUniforms (storage
//                               buffers, atmosphere/frame_blocks.glsl); without
//                               it `lighting` is PlainLightingUniforms (uniform)
//   LIGHTING_READS_TRANSMITTANCE, LIGHTING_READS_SCATTERING (scattering and
//   single Mie), LIGHTING_READS_IRRADIANCE, LIGHTING_READS_SKY_VIEW,
//   LIGHTING_READS_AERIAL_FROXELS (inscatter and transmittance): the tables read
//                               (atmosphere only)
//   LIGHTING_READS_SHADOW       the sun's shadow (every mode): `shadow`,
//                               `shadow_map` (comparison) and `shadow_depth`,
//                               and sun_shadow() (common/sun_shadow.glsl)
#ifndef SKYGLASS_LIGHTING_ENVIRONMENT_GLSL
#define SKYGLASS_LIGHTING_ENVIRONMENT_GLSL

#include "shared/bindings.h"
#include "shared/lighting_types.h"

#ifdef LIGHTING_ATMOSPHERE
#define ATMOSPHERE_LIGHTING_BINDING LIGHTING_ENV_BINDING_LIGHTING
#define ATMOSPHERE_UNIFORMS_BINDING LIGHTING_ENV_BINDING_ATMOSPHERE
#include "atmosphere/frame_blocks.glsl"
#ifdef LIGHTING_READS_TRANSMITTANCE
layout(set = 0, binding = LIGHTING_ENV_BINDING_TRANSMITTANCE) uniform sampler2D transmittance_lut;
#endif
#ifdef LIGHTING_READS_SCATTERING
layout(set = 0, binding = LIGHTING_ENV_BINDING_SCATTERING) uniform sampler3D scattering_lut;
layout(set = 0, binding = LIGHTING_ENV_BINDING_SINGLE_MIE) uniform sampler3D single_mie_lut;
#endif
#ifdef LIGHTING_READS_IRRADIANCE
layout(set = 0, binding = LIGHTING_ENV_BINDING_IRRADIANCE) uniform sampler2D irradiance_lut;
#endif
#ifdef LIGHTING_READS_SKY_VIEW
layout(set = 0, binding = LIGHTING_ENV_BINDING_SKY_VIEW) uniform sampler2D sky_view_lut;
#endif
#ifdef LIGHTING_READS_AERIAL_FROXELS
layout(set = 0, binding = LIGHTING_ENV_BINDING_AERIAL_INSCATTER) uniform sampler3D aerial_inscatter_lut;
layout(set = 0, binding = LIGHTING_ENV_BINDING_AERIAL_TRANSMITTANCE) uniform sampler3D aerial_transmittance_lut;
#endif
#else
layout(set = 0, binding = LIGHTING_ENV_BINDING_LIGHTING) uniform Lighting { PlainLightingUniforms lighting; };
#endif

#ifdef LIGHTING_READS_SHADOW
#include "shared/shadow_types.h"
layout(set = 0, binding = LIGHTING_ENV_BINDING_SHADOW) uniform Shadow { ShadowUniforms shadow; };
layout(set = 0, binding = LIGHTING_ENV_BINDING_SHADOW_MAP) uniform sampler2DShadow shadow_map;
layout(set = 0, binding = LIGHTING_ENV_BINDING_SHADOW_DEPTH) uniform sampler2D shadow_depth;
#include "common/sun_shadow.glsl"
#endif

#endif
