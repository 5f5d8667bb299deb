#pragma once

// How a fragment pass binds the per-frame atmosphere blocks (lighting's
// AtmosphericLightingUniforms and the AtmosphereUniforms): as read-only storage
// buffers, declared in GLSL by shaders/atmosphere/frame_blocks.glsl, which says
// why (lavapipe 22.3 recompiles a shader per draw when a branch reads UBO values).

#include "rendergraph/types.hpp"

#include <vulkan/vulkan_core.h>

namespace skyglass::passes {

inline constexpr VkDescriptorType k_atmosphere_frame_block_descriptor = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
inline constexpr rg::Access k_atmosphere_frame_block_access = rg::Access::StorageBufferRead;
/// The usage the two buffers need on top of VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT
/// (compute nodes still read them as uniform buffers).
inline constexpr VkBufferUsageFlags k_atmosphere_frame_block_usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

}  // namespace skyglass::passes
