# Transparency nodes: interchangeable techniques behind passes/transparency/transparency.hpp.
skyglass_library(skyglass_transparency_passes STATIC
  fragment_pool_sizer.cpp
  transparent_geometry.cpp
  forward_transparency.cpp
  wboit_transparency.cpp
  list_transparency.cpp
  inferred_transparency.cpp
  technique_knobs.cpp
  technique_registry.cpp
  transparency_stats.cpp
)
target_link_libraries(skyglass_transparency_passes PUBLIC skyglass_passes skyglass_atmosphere_passes
  skyglass_lighting_passes)

# The registered techniques by name, in registration order (the rows of
# technique_registry.cpp; tests/renderer/technique_registry_test.cpp checks that
# the two agree). samples/ builds one viewer per name and tests/samples smoke-tests
# each, so a new technique's sample and its tests come from this line.
set_property(GLOBAL PROPERTY SKYGLASS_TRANSPARENCY_TECHNIQUES forward wboit linked-list reference inferred)
