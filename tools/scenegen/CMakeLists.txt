# skyglass-scenegen: deterministic generator of the test scenes (village,
# traffic, teapots) and their procedural models.
add_executable(skyglass-scenegen main.cpp gltf_writer.cpp procedural_assets.cpp scene_layouts.cpp)
skyglass_warnings(skyglass-scenegen)
target_include_directories(skyglass-scenegen PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(skyglass-scenegen PRIVATE skyglass_scene skyglass_io nlohmann_json::nlohmann_json)
target_compile_definitions(skyglass-scenegen PRIVATE SKYGLASS_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
set_target_properties(skyglass-scenegen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
