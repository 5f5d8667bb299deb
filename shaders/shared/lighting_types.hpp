#pragma once
// C++ side of shaders/shared/lighting_types.h.
#include <glm/glm.hpp>

namespace skyglass::gpu {
using vec4 = glm::vec4;
#include "shaders/shared/lighting_types.h"
static_assert(sizeof(AtmosphericLightingUniforms) == 48);
}  // namespace skyglass::gpu
