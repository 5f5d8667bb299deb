# Render-graph nodes, one per file.
skyglass_library(skyglass_passes STATIC
  gbuffer_node.cpp
  tonemap_node.cpp
  readback_node.cpp
  exposure_node.cpp
  lens_warp_node.cpp
  shadow_cascades.cpp
  shadow_map_node.cpp
)
target_link_libraries(skyglass_passes PUBLIC skyglass_rendergraph_executor skyglass_core skyglass_scene skyglass_shaders glm::glm)

# The opaque lighting nodes and the lighting environment they read (with its
# atmosphere tables, passes/atmosphere) sit in their own library so the
# atmosphere nodes can build on skyglass_passes' helpers.
skyglass_library(skyglass_lighting_passes STATIC plain_lighting_node.cpp atmospheric_lighting_node.cpp
  opaque_lighting_inputs.cpp lighting_environment.cpp)
target_link_libraries(skyglass_lighting_passes PUBLIC skyglass_passes skyglass_atmosphere_passes)
