# The `skyglass` command-line tool, built as build/skyglass.
skyglass_library(skyglass_cli_lib STATIC cli_options.cpp engine_request.cpp timing_report.cpp sky_command.cpp
  luts_command.cpp)
# Frames go through the public Engine (skyglass_api_internal holds it as a
# static library); sky and luts drive the atmosphere tables directly.
target_link_libraries(skyglass_cli_lib PUBLIC skyglass_api_internal skyglass_rendergraph_executor
  skyglass_atmosphere_passes skyglass_io)

add_executable(skyglass main.cpp)
skyglass_warnings(skyglass)
target_link_libraries(skyglass PRIVATE skyglass_cli_lib)
set_target_properties(skyglass PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
