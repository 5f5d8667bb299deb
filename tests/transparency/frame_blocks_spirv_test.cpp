// The atmosphere fragment shaders and the fast sky path's per-frame compute
// nodes read the per-frame lighting and AtmosphereUniforms blocks as storage
// buffers, never as uniform buffers: lavapipe 22.3 recompiles a shader on every
// draw or dispatch when one of its branches depends only on uniform-buffer
// values (atmosphere/frame_blocks.glsl).
// Read from the embedded SPIR-V, so it holds without a device and without timing.
#include "shaders/shader_registry.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <span>
#include <string>

namespace {

enum class BlockKind { UniformBuffer, StorageBuffer, Other };

// Kind of every interface block variable, by the name of its block type.
std::map<std::string, BlockKind> blocks_by_type_name(std::span<const uint32_t> words) {
  constexpr uint32_t op_name = 5, op_type_struct = 30, op_type_pointer = 32, op_variable = 59, op_decorate = 71;
  constexpr uint32_t decoration_block = 2, decoration_buffer_block = 3;
  constexpr uint32_t storage_uniform = 2, storage_storage_buffer = 12;
  std::map<uint32_t, std::string> names;
  std::map<uint32_t, uint32_t> block_decoration;                   // struct id -> Block / BufferBlock
  std::map<uint32_t, std::pair<uint32_t, uint32_t>> pointers;     // pointer id -> (storage class, pointee)
  std::map<uint32_t, bool> structs;
  std::map<std::string, BlockKind> out;
  EXPECT_GT(words.size(), 5u);
  for (size_t i = 5; i < words.size();) {
    const uint32_t count = words[i] >> 16, op = words[i] & 0xffffu;
    if (count == 0 || i + count > words.size()) {
      ADD_FAILURE() << "malformed SPIR-V at word " << i;
      break;
    }
    const uint32_t* w = &words[i];
    if (op == op_name) names[w[1]] = reinterpret_cast<const char*>(&w[2]);
    if (op == op_decorate && (w[2] == decoration_block || w[2] == decoration_buffer_block)) block_decoration[w[1]] = w[2];
    if (op == op_type_struct) structs[w[1]] = true;
    if (op == op_type_pointer) pointers[w[1]] = {w[2], w[3]};
    if (op == op_variable && pointers.count(w[1])) {
      const auto [storage, pointee] = pointers[w[1]];
      if (structs.count(pointee) && block_decoration.count(pointee)) {
        BlockKind kind = BlockKind::Other;
        if (storage == storage_storage_buffer ||
            (storage == storage_uniform && block_decoration[pointee] == decoration_buffer_block))
          kind = BlockKind::StorageBuffer;
        else if (storage == storage_uniform)
          kind = BlockKind::UniformBuffer;
        out[names[pointee]] = kind;
      }
    }
    i += count;
  }
  return out;
}

class AtmosphereFrameBlocks : public ::testing::TestWithParam<const char*> {};

void expect_frame_blocks_in_storage_buffers(const char* shader) {
  const std::map<std::string, BlockKind> blocks = blocks_by_type_name(skyglass::shaders::spirv(shader));
  for (const char* name : {"Lighting", "AtmosphereBlock"}) {
    ASSERT_TRUE(blocks.count(name)) << shader << " declares no " << name << " block";
    EXPECT_EQ(blocks.at(name), BlockKind::StorageBuffer)
        << shader << ": " << name << " must be a readonly buffer (atmosphere/frame_blocks.glsl)";
  }
}

TEST_P(AtmosphereFrameBlocks, AreStorageBuffers) {
  const std::map<std::string, BlockKind> blocks = blocks_by_type_name(skyglass::shaders::spirv(GetParam()));
  // The shader's camera block is a uniform buffer: the reader sees uniform buffers.
  ASSERT_TRUE(blocks.count("Camera")) << GetParam();
  EXPECT_EQ(blocks.at("Camera"), BlockKind::UniformBuffer) << GetParam();
  expect_frame_blocks_in_storage_buffers(GetParam());
}

// The fast sky path's table nodes rerun whenever the camera or the sun moves.
TEST(AtmosphereFrameBlocksCompute, FastSkyTableNodesReadStorageBuffers) {
  expect_frame_blocks_in_storage_buffers("atmosphere_sky_view.comp");
  expect_frame_blocks_in_storage_buffers("atmosphere_aerial_perspective.comp");
  const std::map<std::string, BlockKind> froxels = blocks_by_type_name(skyglass::shaders::spirv("atmosphere_aerial_perspective.comp"));
  ASSERT_TRUE(froxels.count("Camera"));
  EXPECT_EQ(froxels.at("Camera"), BlockKind::UniformBuffer);  // the reader sees uniform buffers too
}

INSTANTIATE_TEST_SUITE_P(Shaders, AtmosphereFrameBlocks,
                         ::testing::Values("atmospheric_lighting_full.frag", "atmospheric_lighting_fast.frag",
                                           "atmospheric_lighting_full_surfaces.frag",
                                           "atmospheric_lighting_fast_background.frag",
                                           "atmospheric_lighting_fast_surfaces.frag",
                                           "transparent_forward_atmosphere.frag",
                                           "transparent_forward_atmosphere_fast.frag",
                                           "transparent_wboit_accumulate_atmosphere.frag",
                                           "transparent_wboit_accumulate_atmosphere_fast.frag",
                                           "transparent_list_insert_atmosphere.frag",
                                           "transparent_list_insert_atmosphere_fast.frag",
                                           "transparent_reference_insert_atmosphere.frag",
                                           "transparent_reference_insert_atmosphere_fast.frag",
                                           "inferred_gbuffer_atmosphere.frag", "inferred_lighting_atmosphere.frag",
                                           "inferred_material_atmosphere.frag",
                                           "inferred_gbuffer_atmosphere_fast.frag",
                                           "inferred_material_atmosphere_fast.frag"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           for (char& c : name)
                             if (c == '.') c = '_';
                           return name;
                         });

}  // namespace
