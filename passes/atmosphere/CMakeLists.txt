# skyglass_atmosphere_passes: the atmosphere precomputation as render-graph
# nodes (one per file), the AtmosphereLuts façade, and the query/readback helpers.
skyglass_library(skyglass_atmosphere_passes STATIC
  atmosphere_node.cpp
  transmittance_node.cpp
  direct_irradiance_node.cpp
  single_scattering_node.cpp
  scattering_density_node.cpp
  indirect_irradiance_node.cpp
  multiple_scattering_node.cpp
  order_contribution_node.cpp
  spectral_projection_node.cpp
  atmosphere_luts.cpp
  sky_query_node.cpp
  fast_sky_table_inputs.cpp
  sky_view_node.cpp
  sky_visibility_node.cpp
  aerial_perspective_node.cpp
  lut_readback.cpp
  lut_cache.cpp)
target_link_libraries(skyglass_atmosphere_passes PUBLIC skyglass_atmosphere skyglass_io skyglass_rendergraph_executor skyglass_core
  skyglass_shaders glm::glm)
