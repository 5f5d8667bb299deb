#pragma once
// The SPIR-V of every shader in shaders/, compiled at build time and embedded
// in the binary (see cmake/SkyglassShaders.cmake).
#include <cstdint>
#include <span>
#include <string_view>

namespace skyglass::shaders {
/// SPIR-V words of the shader whose source file is `name` (e.g. "gbuffer.vert").
/// Throws std::runtime_error naming the shader if it was not compiled in.
std::span<const uint32_t> spirv(std::string_view name);
}  // namespace skyglass::shaders
