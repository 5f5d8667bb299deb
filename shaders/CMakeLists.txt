# Every shader of the engine, compiled to SPIR-V and embedded (cmake/SkyglassShaders.cmake).
# A variant is one source compiled with -D defines; C++ names it by its id in the
# generated shaders/shader_ids.hpp (ShaderId::<name with '.' as '_'>).
skyglass_shader(
  fullscreen.vert
  gbuffer.vert
  gbuffer.frag
  deferred_lighting.frag
  tonemap.frag
  exposure.comp
  lens_warp.comp
  shadow_caster.vert
  shadow_caster.frag
)

# Deferred atmospheric lighting, full and fast sky path. The pass draws either once
# or twice, split by the depth test against the G-buffer depth: BACKGROUND for the
# pixels at depth 1 (LESS_OR_EQUAL against a fragment depth of 1), SURFACES for the
# others (GREATER); the full path's background draw runs the one-draw variant
# (passes/atmospheric_lighting_node.cpp).
skyglass_shader_variant(NAME atmospheric_lighting_full.frag SOURCE atmospheric_lighting.frag)
skyglass_shader_variant(NAME atmospheric_lighting_fast.frag SOURCE atmospheric_lighting.frag
                        DEFINES ATMOSPHERE_FAST_SKY)
skyglass_shader_variant(NAME atmospheric_lighting_full_surfaces.frag SOURCE atmospheric_lighting.frag
                        DEFINES ATMOSPHERE_LIGHTING_SURFACES)
skyglass_shader_variant(NAME atmospheric_lighting_fast_background.frag SOURCE atmospheric_lighting.frag
                        DEFINES ATMOSPHERE_FAST_SKY ATMOSPHERE_LIGHTING_BACKGROUND)
skyglass_shader_variant(NAME atmospheric_lighting_fast_surfaces.frag SOURCE atmospheric_lighting.frag
                        DEFINES ATMOSPHERE_FAST_SKY ATMOSPHERE_LIGHTING_SURFACES)

# Atmosphere: precomputation nodes and the query used by `skyglass sky` and the tests.
# The scattering tables are fp16 or fp32 (LutSettings::fp32_scattering): storage
# images name their format in the shader, so each table writer has one variant per format.
skyglass_shader(
  atmosphere/atmosphere_transmittance.comp
  atmosphere/atmosphere_direct_irradiance.comp
)
skyglass_shader_variant(NAME atmosphere_single_scattering_fp16.comp
                        SOURCE atmosphere/atmosphere_single_scattering.comp DEFINES TABLE_FORMAT=rgba16f)
skyglass_shader_variant(NAME atmosphere_single_scattering_fp32.comp
                        SOURCE atmosphere/atmosphere_single_scattering.comp DEFINES TABLE_FORMAT=rgba32f)
skyglass_shader(
  atmosphere/atmosphere_scattering_density.comp
  atmosphere/atmosphere_indirect_irradiance.comp
)
skyglass_shader_variant(NAME atmosphere_multiple_scattering_fp16.comp
                        SOURCE atmosphere/atmosphere_multiple_scattering.comp DEFINES TABLE_FORMAT=rgba16f)
skyglass_shader_variant(NAME atmosphere_multiple_scattering_fp32.comp
                        SOURCE atmosphere/atmosphere_multiple_scattering.comp DEFINES TABLE_FORMAT=rgba32f)
skyglass_shader(
  atmosphere/atmosphere_query.comp
  atmosphere/atmosphere_order_contribution.comp
)
# More than three wavelengths: each band's tables projected onto the channels; the
# accumulate step adds partial sums, the last band's FINISH step writes the tables.
skyglass_shader_variant(NAME atmosphere_spectral_projection_accumulate_fp16.comp
                        SOURCE atmosphere/atmosphere_spectral_projection.comp DEFINES TABLE_FORMAT=rgba16f)
skyglass_shader_variant(NAME atmosphere_spectral_projection_accumulate_fp32.comp
                        SOURCE atmosphere/atmosphere_spectral_projection.comp DEFINES TABLE_FORMAT=rgba32f)
skyglass_shader_variant(NAME atmosphere_spectral_projection_finish_fp16.comp
                        SOURCE atmosphere/atmosphere_spectral_projection.comp DEFINES TABLE_FORMAT=rgba16f FINISH)
skyglass_shader_variant(NAME atmosphere_spectral_projection_finish_fp32.comp
                        SOURCE atmosphere/atmosphere_spectral_projection.comp DEFINES TABLE_FORMAT=rgba32f FINISH)
skyglass_shader(
  atmosphere/atmosphere_spectral_projection_irradiance.comp
  # Fast sky path: per-frame sky-view LUT and aerial-perspective froxels.
  atmosphere/atmosphere_sky_view.comp
  atmosphere/atmosphere_aerial_perspective.comp
  # Sky skipping: does any pixel show the background (docs/sky-skipping.md).
  atmosphere/atmosphere_sky_visibility.comp
)

# Transparency: each technique's shaders, listed next to them.
include(transparency/shaders.cmake)

# Driver probe of the texture level of detail in helper lanes (tests/core/helper_lane_lod_test.cpp).
skyglass_shader(
  ${PROJECT_SOURCE_DIR}/tests/core/shaders/mip_level_probe.vert
  ${PROJECT_SOURCE_DIR}/tests/core/shaders/mip_level_probe.frag
)

skyglass_compile_shaders(skyglass_shaders)
