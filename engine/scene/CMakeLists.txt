# skyglass_scene: the CPU-side scene model and glTF loader. No Vulkan: the
# renderer uploads what this produces.
skyglass_library(skyglass_scene STATIC
  aabb.cpp
  scene.cpp
  view.cpp
  gltf_loader.cpp
  gltf_accessor.cpp
  gltf_geometry.cpp
  gltf_material.cpp
  gltf_image.cpp
  gltf_nodes.cpp
  tangents.cpp
  json_reader.cpp
  scene_file_parse.cpp
  scene_file_compose.cpp
  visibility.cpp
  layer_stack.cpp)
target_link_libraries(skyglass_scene
  PUBLIC glm::glm
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
