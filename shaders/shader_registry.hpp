#pragma once
// The SPIR-V of every shader variant in shaders/CMakeLists.txt, compiled at
// build time and embedded in the binary (see cmake/SkyglassShaders.cmake).
// shaders/shader_ids.hpp, generated from the same list, names each variant.
#include "shaders/shader_ids.hpp"

#include <cstdint>
#include <span>
#include <string_view>

namespace skyglass::shaders {
/// SPIR-V words of a variant.
std::span<const uint32_t> spirv(ShaderId id);
/// SPIR-V words of the variant embedded as `name` (e.g. "gbuffer.vert", name(id)).
/// Throws std::runtime_error naming the shader if it was not compiled in.
std::span<const uint32_t> spirv(std::string_view name);
}  // namespace skyglass::shaders
