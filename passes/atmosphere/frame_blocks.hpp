#pragma once

// How a pass that runs every frame binds the per-frame atmosphere blocks
// (lighting's AtmosphericLightingUniforms and the AtmosphereUniforms): as
// read-only storage buffers, declared in GLSL by shaders/atmosphere/frame_blocks.glsl,
// which says why (lavapipe 22.3 recompiles a shader per draw or dispatch when a
// branch reads UBO values). The fragment passes and the fast sky path's two
// compute nodes (fast_sky_table_inputs.hpp) use it.

#include "rendergraph/types.hpp"

#include <vulkan/vulkan_core.h>

namespace skyglass::passes {

inline constexpr VkDescriptorType k_atmosphere_frame_block_descriptor = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
inline constexpr rg::Access k_atmosphere_frame_block_access = rg::Access::StorageBufferRead;
/// The usage the two buffers need on top of VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT
/// (the precompute nodes, which run only when the LUTs change, still read
/// AtmosphereUniforms as a uniform buffer).
inline constexpr VkBufferUsageFlags k_atmosphere_frame_block_usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

}  // namespace skyglass::passes
