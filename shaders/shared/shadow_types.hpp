#pragma once
// C++ side of shaders/shared/shadow_types.h.
#include <glm/glm.hpp>

namespace skyglass::gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
#include "shaders/shared/shadow_types.h"
static_assert(sizeof(ShadowUniforms) == 4 * 64 + 4 * 16 + 5 * 16);
}  // namespace skyglass::gpu
