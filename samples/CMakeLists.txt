# Sample programs that embed the renderer.
add_subdirectory(orbit)
add_subdirectory(embed_rig)
# One windowed viewer per transparency technique (samples/viewer). "inferred"
# is built too: where this build lacks the technique it exits with a message.
add_subdirectory(viewer)
foreach(technique forward wboit inferred linked-list)
  skyglass_add_transparency_sample(${technique})
endforeach()
