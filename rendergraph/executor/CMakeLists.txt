# The executor: the layer of the render graph that talks to Vulkan (through engine/core).
skyglass_library(skyglass_rendergraph_executor STATIC
  executor.cpp
  imports.cpp
  pass_context.cpp
  resource_pool.cpp
)
target_link_libraries(skyglass_rendergraph_executor PUBLIC skyglass_rendergraph skyglass_core)
