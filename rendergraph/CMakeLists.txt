# The render-graph compiler: a pure C++ library (Vulkan enums, no Vulkan calls).
# One compiler stage per file; compile.cpp runs them in order.
skyglass_library(skyglass_rendergraph STATIC
  access_info.cpp
  compile.cpp
  compile_allocate.cpp
  compile_barriers.cpp
  compile_cache.cpp
  compile_cull.cpp
  compile_schedule.cpp
  compile_validate.cpp
  dot.cpp
  errors.cpp
  graph.cpp
)
target_link_libraries(skyglass_rendergraph PUBLIC Vulkan::Headers)
