# skyglass_atmosphere: the CPU side of the atmosphere (parameters, knobs, cache
# keys, GPU uniforms). No Vulkan: the passes live in passes/atmosphere.
skyglass_library(skyglass_atmosphere STATIC
  atmosphere_parameters.cpp
  lut_settings.cpp
  cache_keys.cpp
  gpu_uniforms.cpp
  spectrum.cpp
  atmosphere_overrides.cpp)
target_link_libraries(skyglass_atmosphere PUBLIC glm::glm)
