# Sample programs that embed the renderer.
add_subdirectory(orbit)
