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
  large_triangles.cpp
  json_reader.cpp
  scene_file_parse.cpp
  scene_file_compose.cpp
  visibility.cpp
  layer_stack.cpp
  gltf_export.cpp)
# libstb: stbi_info_from_memory, to check an image's size before tinygltf
# decodes it (gltf_image.cpp). SYSTEM: third-party headers must not trip -Werror.
find_library(STB_LIBRARY stb REQUIRED)
target_include_directories(skyglass_scene SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(skyglass_scene
  PUBLIC glm::glm
  PRIVATE skyglass_tinygltf nlohmann_json::nlohmann_json ${STB_LIBRARY})
