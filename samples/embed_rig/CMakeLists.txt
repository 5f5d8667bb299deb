# A stand-in camera-in-the-loop rig on the public API (Skyglass::engine); it
# links skyglass_io only for its own EXR writer.
add_executable(skyglass_embed_rig main.cpp)
skyglass_warnings(skyglass_embed_rig)
target_link_libraries(skyglass_embed_rig PRIVATE Skyglass::engine skyglass_io)
set_target_properties(skyglass_embed_rig PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
