# The transparency samples' shared viewer: window + swapchain presentation,
# camera and sun controls, view cycling, the timing readout and the headless
# mode. Each sample executable is sample_main.cpp with a technique name.
skyglass_library(skyglass_viewer STATIC
  viewer_options.cpp viewer_scene.cpp fly_camera.cpp frame_log.cpp glfw_window.cpp window_input.cpp
  swapchain_presenter.cpp viewer.cpp)
target_link_libraries(skyglass_viewer PUBLIC skyglass_api_internal skyglass_io glfw)

# skyglass_add_transparency_sample(forward) -> build/skyglass-sample-forward
function(skyglass_add_transparency_sample technique)
  set(target skyglass-sample-${technique})
  add_executable(${target} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/sample_main.cpp)
  skyglass_warnings(${target})
  target_link_libraries(${target} PRIVATE skyglass_viewer)
  target_compile_definitions(${target} PRIVATE SKYGLASS_SAMPLE_TECHNIQUE="${technique}"
    SKYGLASS_SAMPLE_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/assets/scenes/example.json")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endfunction()
