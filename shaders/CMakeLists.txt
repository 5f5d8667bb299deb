# Every shader of the engine, compiled to SPIR-V and embedded (cmake/SkyglassShaders.cmake).
skyglass_compile_shaders(skyglass_shaders
  fullscreen.vert
  gbuffer.vert
  gbuffer.frag
  deferred_lighting.frag
  tonemap.frag
  exposure.comp
  lens_warp.comp
  atmospheric_lighting_full.frag
  atmospheric_lighting_fast.frag
  # The same lighting as two draws split by the depth test (the full path's background
  # draw runs atmospheric_lighting_full.frag; passes/atmospheric_lighting_pass.cpp).
  atmospheric_lighting_full_surfaces.frag
  atmospheric_lighting_fast_background.frag
  atmospheric_lighting_fast_surfaces.frag
  # Atmosphere (issue 3): precomputation nodes and the query used by `skyglass sky` and the tests.
  atmosphere/atmosphere_transmittance.comp
  atmosphere/atmosphere_direct_irradiance.comp
  atmosphere/atmosphere_single_scattering_fp16.comp
  atmosphere/atmosphere_single_scattering_fp32.comp
  atmosphere/atmosphere_scattering_density.comp
  atmosphere/atmosphere_indirect_irradiance.comp
  atmosphere/atmosphere_multiple_scattering_fp16.comp
  atmosphere/atmosphere_multiple_scattering_fp32.comp
  atmosphere/atmosphere_query.comp
  atmosphere/atmosphere_order_contribution.comp
  # More than three wavelengths: each band's tables projected onto the channels.
  atmosphere/atmosphere_spectral_projection_accumulate_fp16.comp
  atmosphere/atmosphere_spectral_projection_accumulate_fp32.comp
  atmosphere/atmosphere_spectral_projection_finish_fp16.comp
  atmosphere/atmosphere_spectral_projection_finish_fp32.comp
  atmosphere/atmosphere_spectral_projection_irradiance.comp
  # Fast sky path (issue 10): per-frame sky-view LUT and aerial-perspective froxels.
  atmosphere/atmosphere_sky_view.comp
  atmosphere/atmosphere_aerial_perspective.comp
  # Sky skipping: does any pixel show the background (docs/sky-skipping.md).
  atmosphere/atmosphere_sky_visibility.comp
  # Transparency (issue 5): one geometry shader per technique and lighting mode, and the resolves.
  transparency/transparent_forward_plain.frag
  transparency/transparent_forward_atmosphere.frag
  transparency/transparent_forward_atmosphere_fast.frag
  transparency/transparent_wboit_accumulate_plain.frag
  transparency/transparent_wboit_accumulate_atmosphere.frag
  transparency/transparent_wboit_accumulate_atmosphere_fast.frag
  transparency/transparent_wboit_composite.frag
  transparency/transparent_list_insert_plain.frag
  transparency/transparent_list_insert_atmosphere.frag
  transparency/transparent_list_insert_atmosphere_fast.frag
  transparency/transparent_list_resolve_k8.comp
  transparency/transparent_list_resolve_k16.comp
  transparency/transparent_list_resolve_k32.comp
  transparency/transparent_reference_insert_plain.frag
  transparency/transparent_reference_insert_atmosphere.frag
  transparency/transparent_reference_insert_atmosphere_fast.frag
  transparency/transparent_reference_resolve.comp
  # Inferred lighting (issue 6): stippled G-buffer, lighting, DSF material pass.
  transparency/inferred_depth.frag
  transparency/inferred_gbuffer_plain.frag
  transparency/inferred_gbuffer_atmosphere.frag
  transparency/inferred_lighting_plain.frag
  transparency/inferred_lighting_atmosphere.frag
  transparency/inferred_material_plain.frag
  transparency/inferred_material_atmosphere.frag
  transparency/inferred_gbuffer_atmosphere_fast.frag
  transparency/inferred_material_atmosphere_fast.frag
  # Driver probe of the texture level of detail in helper lanes (tests/core/helper_lane_lod_test.cpp).
  ${PROJECT_SOURCE_DIR}/tests/core/shaders/mip_level_probe.vert
  ${PROJECT_SOURCE_DIR}/tests/core/shaders/mip_level_probe.frag
)
