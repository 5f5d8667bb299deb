# skyglass_core: the Vulkan layer everything else stands on (device, memory,
# buffers, images, transfers, timing, validation). Nothing here includes upward.
skyglass_library(skyglass_core STATIC
  block_allocator.cpp
  buffer.cpp
  context.cpp
  device_selection.cpp
  errors.cpp
  formats.cpp
  image.cpp
  memory.cpp
  object_counts.cpp
  pipeline.cpp
  pipeline_cache.cpp
  descriptors.cpp
  sampler.cpp
  timing.cpp
  transfer.cpp
  barriers.cpp
  driver_quirks.cpp
  validation.cpp
)
target_link_libraries(skyglass_core PUBLIC Vulkan::Vulkan skyglass_shaders)
