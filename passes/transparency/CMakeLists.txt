# Transparency nodes: interchangeable techniques behind passes/transparency/transparency.hpp.
skyglass_library(skyglass_transparency_passes STATIC
  fragment_pool_sizer.cpp
  transparent_geometry.cpp
  forward_transparency.cpp
  wboit_transparency.cpp
  list_transparency.cpp
  inferred_transparency.cpp
  technique_registry.cpp
)
target_link_libraries(skyglass_transparency_passes PUBLIC skyglass_passes skyglass_atmosphere_passes
  skyglass_lighting_passes)
