# Sample programs that embed the renderer.
add_subdirectory(orbit)
add_subdirectory(embed_rig)
# One windowed viewer per registered transparency technique (samples/viewer).
add_subdirectory(viewer)
get_property(techniques GLOBAL PROPERTY SKYGLASS_TRANSPARENCY_TECHNIQUES)
foreach(technique ${techniques})
  skyglass_add_transparency_sample(${technique})
endforeach()
