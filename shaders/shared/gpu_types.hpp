#pragma once
// C++ side of shaders/shared/gpu_types.h: GLSL vector and matrix names mapped to GLM.
#include <glm/glm.hpp>

namespace skyglass::gpu {
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
#include "shaders/shared/gpu_types.h"

static_assert(sizeof(DrawConstants) == 128, "push constants must fit the guaranteed 128 bytes");
static_assert(sizeof(CameraUniforms) % 16 == 0);
static_assert(sizeof(MaterialData) == 240);
}  // namespace skyglass::gpu
