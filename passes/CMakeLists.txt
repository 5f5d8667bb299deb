# Render-graph nodes, one per file.
skyglass_library(skyglass_passes STATIC
  gbuffer_pass.cpp
  deferred_lighting_pass.cpp
  tonemap_pass.cpp
  readback_pass.cpp
)
target_link_libraries(skyglass_passes PUBLIC skyglass_rendergraph_executor skyglass_core skyglass_scene skyglass_shaders glm::glm)
