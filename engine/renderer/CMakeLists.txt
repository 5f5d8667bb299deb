# The renderer: assembles each frame's graph from passes/ for a loaded scene.
skyglass_library(skyglass_renderer STATIC
  draw_culling.cpp
  gpu_scene.cpp
  frame_composition.cpp
  frame_shape.cpp
  renderer.cpp
)
target_link_libraries(skyglass_renderer PUBLIC skyglass_lighting_passes skyglass_transparency_passes skyglass_passes skyglass_scene skyglass_core)
