# The `skyglass` command-line tool, built as build/skyglass.
skyglass_library(skyglass_cli_lib STATIC cli_options.cpp lut_knobs.cpp timing_report.cpp sky_command.cpp luts_command.cpp)
target_link_libraries(skyglass_cli_lib PUBLIC skyglass_rendergraph_executor skyglass_atmosphere_passes skyglass_transparency_passes skyglass_io)

add_executable(skyglass main.cpp)
skyglass_warnings(skyglass)
target_link_libraries(skyglass PRIVATE skyglass_cli_lib skyglass_renderer skyglass_io skyglass_sun)
set_target_properties(skyglass PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
