#pragma once
// C++ side of shaders/shared/atmosphere_types.h (GLSL names mapped onto GLM).
#include <glm/glm.hpp>

namespace skyglass::gpu {
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
#include "shaders/shared/atmosphere_types.h"

static_assert(sizeof(AtmosphereUniforms) == 12 * 16);
static_assert(sizeof(AtmospherePrecomputeConstants) <= 128, "push constants must fit the guaranteed 128 bytes");
}  // namespace skyglass::gpu
