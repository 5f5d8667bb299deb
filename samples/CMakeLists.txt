# Sample programs that embed the renderer.
add_subdirectory(orbit)
add_subdirectory(embed_rig)
