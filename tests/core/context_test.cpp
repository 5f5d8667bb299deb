// Context: device choice and logging, features, environment options, the pipeline
// cache file, and a clean (leak-free) teardown that validation would flag otherwise.
#include "engine/core/context.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "engine/core/pipeline_cache.hpp"
#include "engine/core/sampler.hpp"
#include "engine/core/timing.hpp"
#include "tests/support/vulkan_test.hpp"

using namespace skyglass;
using namespace skyglass::core;

namespace {

class ContextTest : public test::VulkanTest {};

// A private scratch directory per test process.
std::filesystem::path scratch_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("skyglass-core-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

// Quiet option set for private contexts (the fixture's one already logged).
ContextOptions quiet_options() {
  ContextOptions o = test::test_context_options();
  o.verbose = false;
  return o;
}

}  // namespace

TEST_F(ContextTest, ChoosesAVulkan13DeviceWithOneQueue) {
  const DeviceInfo& info = ctx().info();
  EXPECT_FALSE(info.name.empty());
  EXPECT_FALSE(info.driver_name.empty());
  EXPECT_GE(ctx().properties().apiVersion, VK_API_VERSION_1_3);
  EXPECT_EQ(info.api_version.rfind("1.", 0), 0u) << info.api_version;
  EXPECT_EQ(info.is_software, info.type == VK_PHYSICAL_DEVICE_TYPE_CPU);
  EXPECT_NE(ctx().queue(), VK_NULL_HANDLE);
  EXPECT_GT(ctx().timestamp_valid_bits(), 0u);
  const EnabledFeatures& f = ctx().features();
  EXPECT_TRUE(f.dynamic_rendering && f.synchronization2 && f.maintenance4);
  EXPECT_TRUE(f.scalar_block_layout && f.host_query_reset && f.timeline_semaphore);
  EXPECT_TRUE(f.independent_blend && f.fragment_stores_and_atomics);
  EXPECT_TRUE(f.push_descriptor);
  EXPECT_NE(vkGetDeviceProcAddr(ctx().device(), "vkCmdPushDescriptorSetKHR"), nullptr);
  EXPECT_NE(ctx().pipeline_cache(), VK_NULL_HANDLE);
}

TEST(ContextStandalone, LogsChosenDeviceOnOneLine) {
  ContextOptions options = test::test_context_options();
  options.verbose = true;
  testing::internal::CaptureStderr();
  std::string name;
  {
    Context context(options);
    name = context.info().name;
  }
  const std::string log = testing::internal::GetCapturedStderr();
  const auto line_start = log.find("[skyglass] device: " + name);
  ASSERT_NE(line_start, std::string::npos) << log;
  const std::string line = log.substr(line_start, log.find('\n', line_start) - line_start);
  EXPECT_NE(line.find("driver: "), std::string::npos) << line;
  EXPECT_NE(line.find("Vulkan 1.3"), std::string::npos) << line;
  EXPECT_NE(line.find("validation on (+sync)"), std::string::npos) << line;
}

TEST(ContextStandalone, UnknownDeviceNameListsAvailableDevices) {
  ContextOptions options = quiet_options();
  options.validation = false;
  options.device_name = "no-such-gpu-xyz";
  try {
    Context context(options);
    FAIL() << "a Context was created for a device that does not exist";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no-such-gpu-xyz"), std::string::npos) << what;
    EXPECT_NE(what.find("available devices"), std::string::npos) << what;
    EXPECT_NE(what.find("Vulkan 1."), std::string::npos) << what;  // each device is described
  }
}

TEST(ContextStandalone, DeviceNameMatchesCaseInsensitiveSubstring) {
  const std::string name = test::VulkanTest::shared_context().info().name;
  ContextOptions options = quiet_options();
  options.validation = false;
  std::string upper = name.substr(0, 4);
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  options.device_name = upper;
  Context context(options);
  EXPECT_EQ(context.info().name, name);
}

TEST(ContextStandalone, OptionsFromEnvironment) {
  setenv("SKYGLASS_VALIDATION", "1", 1);
  setenv("SKYGLASS_DEVICE", "llvm", 1);
  setenv("SKYGLASS_PIPELINE_CACHE", "/tmp/x/cache.bin", 1);
  ContextOptions o = ContextOptions::from_environment();
  EXPECT_TRUE(o.validation);
  EXPECT_EQ(o.device_name, "llvm");
  EXPECT_EQ(o.pipeline_cache_path, "/tmp/x/cache.bin");
  setenv("SKYGLASS_VALIDATION", "0", 1);
  unsetenv("SKYGLASS_DEVICE");
  unsetenv("SKYGLASS_PIPELINE_CACHE");
  setenv("XDG_CACHE_HOME", "/tmp/xdg-cache", 1);
  o = ContextOptions::from_environment();
  EXPECT_FALSE(o.validation);
  EXPECT_TRUE(o.device_name.empty());
  EXPECT_EQ(o.pipeline_cache_path, "/tmp/xdg-cache/skyglass/pipeline_cache.bin");
  unsetenv("XDG_CACHE_HOME");
  setenv("HOME", "/home/tester", 1);
  EXPECT_EQ(ContextOptions::from_environment().pipeline_cache_path,
            "/home/tester/.cache/skyglass/pipeline_cache.bin");
  unsetenv("SKYGLASS_VALIDATION");
}

TEST(ContextStandalone, PipelineCacheIsSavedAndBadFilesAreIgnored) {
  const auto dir = scratch_dir("cache");
  const std::string path = (dir / "nested" / "pipeline_cache.bin").string();
  ContextOptions options = quiet_options();
  options.validation = false;  // this test is about files; keep it fast
  options.pipeline_cache_path = path;
  VkPhysicalDeviceProperties properties;
  {
    Context context(options);
    properties = context.properties();
    context.save_pipeline_cache();
  }
  ASSERT_TRUE(std::filesystem::exists(path));  // directories were created
  std::string warning;
  EXPECT_FALSE(load_pipeline_cache_file(path, properties, warning).empty());
  EXPECT_TRUE(warning.empty()) << warning;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "nested"))
    EXPECT_EQ(entry.path().filename(), "pipeline_cache.bin") << "temporary file left behind";

  // A foreign cache (wrong UUID) is rejected before it reaches the driver.
  VkPhysicalDeviceProperties other = properties;
  other.pipelineCacheUUID[0] ^= 0xff;
  EXPECT_TRUE(load_pipeline_cache_file(path, other, warning).empty());
  EXPECT_NE(warning.find("another driver version"), std::string::npos) << warning;

  // Garbage on disk: the context still starts (with a warning) and rewrites the file.
  { std::ofstream(path, std::ios::binary | std::ios::trunc) << "not a pipeline cache"; }
  EXPECT_TRUE(load_pipeline_cache_file(path, properties, warning).empty());
  EXPECT_FALSE(warning.empty());
  testing::internal::CaptureStderr();
  { Context context(options); }
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_NE(log.find("ignoring pipeline cache"), std::string::npos) << log;
  EXPECT_FALSE(load_pipeline_cache_file(path, properties, warning).empty()) << warning;
  std::filesystem::remove_all(dir);
}

TEST(ContextStandalone, TeardownIsCleanAfterUsingEveryWrapper) {
  std::shared_ptr<ValidationMessenger> messenger;
  {
    Context context(quiet_options());
    messenger = context.shared_validation();
    Buffer buffer(context, 4096, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::DeviceLocal, "b");
    Image image(context, {.width = 16,
                          .height = 16,
                          .format = VK_FORMAT_R8G8B8A8_UNORM,
                          .usage = VK_IMAGE_USAGE_SAMPLED_BIT,
                          .name = "i"});
    Sampler sampler(context, VK_FILTER_LINEAR, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR,
                    VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                    VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
    GpuTimer timer(context, 4);
    context.immediate([&](VkCommandBuffer cmd) {
      timer.reset(cmd);
      timer.write(cmd);
      vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 7);
      timer.write(cmd);
    });
    EXPECT_EQ(timer.read_ms().size(), 2u);
    EXPECT_EQ(messenger->error_count(), 0u);
  }
  EXPECT_EQ(messenger->error_count() + messenger->warning_count(), 0u)
      << (messenger->messages().empty() ? "" : messenger->messages().front());
}

TEST(ContextStandalone, LeakedObjectIsReportedAtDestroyDevice) {
  std::shared_ptr<ValidationMessenger> messenger;
  {
    Context context(quiet_options());
    messenger = context.shared_validation();
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = 256;
    info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VkBuffer leaked = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateBuffer(context.device(), &info, nullptr, &leaked), VK_SUCCESS);
    EXPECT_EQ(messenger->error_count(), 0u);
  }  // deliberately never destroyed: vkDestroyDevice must complain
  EXPECT_GT(messenger->error_count(), 0u);
  bool named_buffer = false;
  for (const std::string& m : messenger->messages())
    named_buffer |= m.find("VkBuffer") != std::string::npos;
  EXPECT_TRUE(named_buffer);
}

TEST_F(ContextTest, ImmediateRunsCommandsAndReportsTime) {
  Buffer buffer(ctx(), 1024, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback, "fill");
  std::memset(buffer.mapped(), 0, 1024);
  const double ms = ctx().immediate([&](VkCommandBuffer cmd) {
    vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 0xdeadbeef);
    VkMemoryBarrier2 to_host{};
    to_host.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
    to_host.srcStageMask = VK_PIPELINE_STAGE_2_CLEAR_BIT;
    to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dep{};
    dep.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &to_host;
    vkCmdPipelineBarrier2(cmd, &dep);
  });
  EXPECT_GT(ms, 0.0);
  EXPECT_LT(ms, 5000.0);
  const auto* words = static_cast<const uint32_t*>(buffer.mapped());
  EXPECT_EQ(words[0], 0xdeadbeefu);
  EXPECT_EQ(words[255], 0xdeadbeefu);
}

TEST_F(ContextTest, ImmediateFreesTheCommandBufferWhenRecordingThrows) {
  EXPECT_THROW(ctx().immediate([](VkCommandBuffer) { throw std::runtime_error("boom"); }),
               std::runtime_error);
  // The pool is still usable and nothing leaked (the process teardown would say so).
  EXPECT_GE(ctx().immediate([](VkCommandBuffer) {}), 0.0);
}
