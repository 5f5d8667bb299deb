#pragma once
// Base fixture for every Vulkan test. One Context per test process, created on
// first use with validation and synchronization validation ALWAYS on (whatever
// SKYGLASS_VALIDATION says) and the device from SKYGLASS_DEVICE when set. A test
// fails if it produced any validation warning or error; leaks are checked when the
// process ends (the Context is destroyed in a gtest Environment and vkDestroyDevice
// reports live objects).
//
//   class MyTest : public skyglass::test::VulkanTest {};
//   TEST_F(MyTest, Works) { core::Buffer b(ctx(), 256, usage, core::MemoryUsage::Upload, "b"); }
//
// A test that provokes validation messages on purpose must call
// ctx().validation().reset() before it ends. Destroy every Vulkan object the test
// made before it returns (RAII members or locals do this).
#include <gtest/gtest.h>

#include "engine/core/context.hpp"

namespace skyglass::test {

class VulkanTest : public ::testing::Test {
 public:
  /// The shared context (created on first call). Also usable from non-fixture tests.
  static core::Context& shared_context();

 protected:
  void SetUp() override;
  void TearDown() override;
  core::Context& ctx() { return shared_context(); }
};

/// Options the fixture uses, for tests that need a second, private Context.
core::ContextOptions test_context_options();

}  // namespace skyglass::test
