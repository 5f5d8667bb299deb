#include "tests/support/vulkan_test.hpp"

#include <cstdlib>
#include <memory>
#include <sstream>

namespace skyglass::test {

namespace {

std::unique_ptr<core::Context>& context_slot() {
  static std::unique_ptr<core::Context> context;
  return context;
}

std::string join(const std::vector<std::string>& messages) {
  std::ostringstream out;
  for (const std::string& m : messages) out << "\n  " << m;
  return out.str();
}

// Destroys the shared context after the last test, while gtest can still report:
// vkDestroyDevice names every leaked object as a validation error.
class SharedContextEnvironment : public ::testing::Environment {
 public:
  void TearDown() override {
    std::unique_ptr<core::Context>& context = context_slot();
    if (!context) return;
    std::shared_ptr<core::ValidationMessenger> messenger = context->shared_validation();
    messenger->reset();
    context.reset();
    if (messenger->error_count() + messenger->warning_count() > 0)
      ADD_FAILURE() << "validation messages while destroying the shared Context (leaked objects?):"
                    << join(messenger->messages());
  }
};

// Registered at static-initialisation time; this file is linked into every binary
// that uses VulkanTest, because the fixture's methods live here.
[[maybe_unused]] ::testing::Environment* const k_environment =
    ::testing::AddGlobalTestEnvironment(new SharedContextEnvironment);

}  // namespace

core::ContextOptions test_context_options() {
  core::ContextOptions options;
  options.validation = true;
  options.sync_validation = true;
  options.fatal_validation = false;  // count, and fail in TearDown with every message
  if (const char* device = std::getenv("SKYGLASS_DEVICE")) options.device_name = device;
  options.pipeline_cache_path.clear();  // tests never touch the user's cache
  options.verbose = true;
  return options;
}

core::Context& VulkanTest::shared_context() {
  std::unique_ptr<core::Context>& context = context_slot();
  if (!context) context = std::make_unique<core::Context>(test_context_options());
  return *context;
}

void VulkanTest::SetUp() {
  ctx().validation().reset();
}

void VulkanTest::TearDown() {
  core::Context& context = ctx();
  vkDeviceWaitIdle(context.device());
  core::ValidationMessenger& v = context.validation();
  if (v.error_count() + v.warning_count() > 0) {
    ADD_FAILURE() << v.error_count() << " validation error(s) and " << v.warning_count()
                  << " warning(s):" << join(v.messages());
    v.reset();
  }
}

}  // namespace skyglass::test
