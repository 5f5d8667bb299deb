#pragma once
// C++ side of shaders/shared/transparency_types.h.
#include <glm/glm.hpp>

namespace skyglass::gpu {
using uvec4 = glm::uvec4;
#include "shaders/shared/transparency_types.h"
static_assert(sizeof(ListUniforms) == 32);
static_assert(sizeof(glm::uvec4) == LIST_NODE_BYTES, "the fp16 node is one uvec4 in the shader");
static_assert(2 * sizeof(glm::uvec4) == LIST_NODE_FP32_BYTES, "the fp32 node is two uvec4 in the shader");
}  // namespace skyglass::gpu
