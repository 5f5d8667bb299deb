#include "engine/core/context.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "engine/core/device_selection.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/pipeline_cache.hpp"
#include "engine/core/timing.hpp"

namespace skyglass::core {

namespace {

constexpr const char* k_validation_layer = "VK_LAYER_KHRONOS_validation";

bool has_layer(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  for (uint32_t i = 0; i < count; ++i)
    if (std::strcmp(layers[i].layerName, name) == 0) return true;
  return false;
}

bool has_instance_extension(const char* layer, const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceExtensionProperties(layer, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data());
  for (uint32_t i = 0; i < count; ++i)
    if (std::strcmp(extensions[i].extensionName, name) == 0) return true;
  return false;
}

std::string version_string(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
         "." + std::to_string(VK_API_VERSION_PATCH(v));
}

}  // namespace

bool env_true(const char* name) {
  const char* v = std::getenv(name);
  if (!v) return false;
  std::string s(v);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s == "1" || s == "true" || s == "on" || s == "yes";
}

uint64_t memory_budget_from_environment() {
  const char* v = std::getenv("SKYGLASS_MEMORY_BUDGET_MIB");
  if (!v || !v[0]) return 0;
  char* end = nullptr;
  const double mib = std::strtod(v, &end);
  if (end == v || *end != '\0' || !(mib > 0.0) || mib > 1e9)
    throw std::invalid_argument(std::string("SKYGLASS_MEMORY_BUDGET_MIB='") + v +
                                "': give the device memory budget in MiB, a number > 0 (unset it for no budget)");
  return static_cast<uint64_t>(mib * 1024.0 * 1024.0);
}

ContextOptions ContextOptions::from_environment() {
  ContextOptions o;
  o.validation = env_true("SKYGLASS_VALIDATION");
  if (const char* device = std::getenv("SKYGLASS_DEVICE")) o.device_name = device;
  if (const char* cache = std::getenv("SKYGLASS_PIPELINE_CACHE")) {
    o.pipeline_cache_path = cache;
  } else if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && xdg[0]) {
    o.pipeline_cache_path = std::string(xdg) + "/skyglass/pipeline_cache.bin";
  } else if (const char* home = std::getenv("HOME"); home && home[0]) {
    o.pipeline_cache_path = std::string(home) + "/.cache/skyglass/pipeline_cache.bin";
  }
  o.memory_budget_bytes = memory_budget_from_environment();
  return o;
}

Context::Context(const ContextOptions& options)
    : options_(options), validation_(std::make_shared<ValidationMessenger>()) {
  // A throwing constructor runs no destructor: release what was created so far.
  try {
    create_instance();
    create_device();
    memory_ = std::make_unique<MemoryAllocator>(device_, physical_device_, properties_.limits,
                                                features_.buffer_device_address);
    memory_->set_budget(options.memory_budget_bytes);
    VkCommandPoolCreateInfo pool{};
    pool.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    pool.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;  // every buffer is one-shot
    pool.queueFamilyIndex = queue_family_;
    vk_check(vkCreateCommandPool(device_, &pool, nullptr, &command_pool_), "vkCreateCommandPool");
    VkFenceCreateInfo fence{};
    fence.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    vk_check(vkCreateFence(device_, &fence, nullptr, &fence_), "vkCreateFence");
    create_pipeline_cache();
    validation_->set_fatal(options_.fatal_validation);
  } catch (...) {
    destroy();
    throw;
  }
  if (options_.verbose)
    std::fprintf(stderr,
                 "[skyglass] device: %s (%s%s) | driver: %s, %s | Vulkan %s | validation %s\n",
                 info_.name.c_str(), to_string(info_.type), info_.is_software ? ", software" : "",
                 info_.driver_name.c_str(), info_.driver_info.c_str(), info_.api_version.c_str(),
                 !options_.validation       ? "off"
                 : options_.sync_validation ? "on (+sync)"
                                            : "on");
}

EnabledFeatures NoDevice::all_features() {
  EnabledFeatures f;
  f.dynamic_rendering = f.synchronization2 = f.maintenance4 = true;
  f.scalar_block_layout = f.host_query_reset = f.timeline_semaphore = true;
  f.independent_blend = f.fragment_stores_and_atomics = f.push_descriptor = true;
  f.shader_float16 = f.buffer_device_address = f.shader_int64 = f.sampler_anisotropy = true;
  f.storage_image_read_without_format = f.storage_image_write_without_format = true;
  f.conditional_rendering = true;
  return f;
}

Context::Context(const NoDevice& no_device)
    : validation_(std::make_shared<ValidationMessenger>()), features_(no_device.features) {
  options_.verbose = false;
  info_.name = "no device";
  info_.driver_name = "none";
  info_.api_version = "1.3.0";
  // Limits the engine's nodes read while they are built: those of a desktop GPU.
  VkPhysicalDeviceLimits& l = properties_.limits;
  l.maxImageDimension1D = l.maxImageDimension2D = 16384;
  l.maxImageDimension3D = 2048;
  l.maxImageArrayLayers = 2048;
  l.maxStorageBufferRange = 1u << 30;
  l.maxUniformBufferRange = 65536;
  l.maxPushConstantsSize = 256;
  l.maxSamplerAnisotropy = 16.0f;
  l.maxBoundDescriptorSets = 8;
  l.maxComputeWorkGroupSize[0] = l.maxComputeWorkGroupSize[1] = l.maxComputeWorkGroupSize[2] = 1024;
  l.maxComputeWorkGroupInvocations = 1024;
  l.minStorageBufferOffsetAlignment = l.minUniformBufferOffsetAlignment = 64;
  l.nonCoherentAtomSize = 64;
  properties_.apiVersion = VK_API_VERSION_1_3;
}

Context::~Context() {
  if (device_) vkDeviceWaitIdle(device_);
  try {
    save_pipeline_cache();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "[skyglass] warning: %s\n", e.what());
  }
  destroy();
}

void Context::destroy() noexcept {
  if (device_) {
    if (pipeline_cache_) vkDestroyPipelineCache(device_, pipeline_cache_, nullptr);
    if (fence_) vkDestroyFence(device_, fence_, nullptr);
    if (command_pool_) vkDestroyCommandPool(device_, command_pool_, nullptr);
    memory_.reset();
    // Validation reports every object still alive here as a leak.
    vkDestroyDevice(device_, nullptr);
  }
  pipeline_cache_ = VK_NULL_HANDLE;
  fence_ = VK_NULL_HANDLE;
  command_pool_ = VK_NULL_HANDLE;
  device_ = VK_NULL_HANDLE;
  if (instance_) {
    validation_->detach();
    vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
  }
}

void Context::create_instance() {
  uint32_t loader_version = VK_API_VERSION_1_0;
  vkEnumerateInstanceVersion(&loader_version);
  if (loader_version < VK_API_VERSION_1_3)
    throw std::runtime_error("the Vulkan loader is " + version_string(loader_version) +
                             "; Skyglass needs 1.3: update libvulkan1");

  std::vector<const char*> layers, extensions;
  // Debug utils without the layer still names objects for RenderDoc and friends.
  const bool debug_utils = has_instance_extension(nullptr, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (options_.validation) {
    if (!has_layer(k_validation_layer))
      throw std::runtime_error(
          "validation requested (SKYGLASS_VALIDATION=1 or a test) but VK_LAYER_KHRONOS_validation "
          "is missing: install vulkan-validationlayers");
    if (!debug_utils)
      throw std::runtime_error("validation needs VK_EXT_debug_utils, which the loader lacks");
    layers.push_back(k_validation_layer);
  }
  if (debug_utils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  for (const std::string& name : options_.instance_extensions) {
    if (!has_instance_extension(nullptr, name.c_str()))
      throw std::runtime_error("the Vulkan loader lacks the instance extension " + name +
                               " (needed to show a window): install the driver's window-system support "
                               "or run without a window");
    extensions.push_back(name.c_str());
  }

  VkApplicationInfo app{};

  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = "Skyglass";
  app.pEngineName = "Skyglass";
  app.apiVersion = VK_API_VERSION_1_3;

  VkInstanceCreateInfo info{};

  info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  info.pApplicationInfo = &app;

  // pNext chain: the messenger (catches vkCreateInstance/vkDestroyInstance messages),
  // then validation features turning on synchronization validation.
  VkDebugUtilsMessengerCreateInfoEXT messenger = validation_->create_info();
  const VkValidationFeatureEnableEXT enables[] = {
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{};
  features.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
  if (options_.validation) {
    info.pNext = &messenger;
    if (options_.sync_validation) {
      if (!has_instance_extension(k_validation_layer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME))
        throw std::runtime_error(
            "the validation layer lacks VK_EXT_validation_features, needed "
            "for synchronization validation: update vulkan-validationlayers");
      extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
      // Debug printf stays off: it rewrites shaders and reserves a descriptor set.
      features.enabledValidationFeatureCount = 1;
      features.pEnabledValidationFeatures = enables;
      messenger.pNext = &features;
    }
  }
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  vk_check(vkCreateInstance(&info, nullptr, &instance_), "vkCreateInstance (Vulkan 1.3)");

  if (options_.validation) validation_->attach(instance_);
  if (debug_utils)
    set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
}

void Context::create_device() {
  const DeviceChoice choice = choose_physical_device(instance_, options_.device_name);
  physical_device_ = choice.device;
  queue_family_ = choice.queue_family;

  VkPhysicalDeviceDriverProperties driver{};

  driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
  VkPhysicalDeviceProperties2 properties2{};
  properties2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
  properties2.pNext = &driver;
  vkGetPhysicalDeviceProperties2(physical_device_, &properties2);
  properties_ = properties2.properties;
  info_.name = properties_.deviceName;
  info_.driver_name = driver.driverName;
  info_.driver_info = driver.driverInfo;
  info_.api_version = version_string(properties_.apiVersion);
  info_.type = properties_.deviceType;
  info_.is_software = properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;

  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &family_count, families.data());
  timestamp_valid_bits_ = families[queue_family_].timestampValidBits;

  // What the device has...
  VkPhysicalDeviceConditionalRenderingFeaturesEXT has_conditional{};
  has_conditional.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_CONDITIONAL_RENDERING_FEATURES_EXT;
  VkPhysicalDeviceVulkan13Features has13{};
  has13.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES;
  VkPhysicalDeviceVulkan12Features has12{};
  has12.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES;
  VkPhysicalDeviceFeatures2 has{};
  has.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  has.pNext = &has12;
  has12.pNext = &has13;
  uint32_t extension_count = 0;
  vkEnumerateDeviceExtensionProperties(physical_device_, nullptr, &extension_count, nullptr);
  std::vector<VkExtensionProperties> available(extension_count);
  vkEnumerateDeviceExtensionProperties(physical_device_, nullptr, &extension_count,
                                       available.data());
  const auto has_extension = [&](const char* name) {
    for (const VkExtensionProperties& e : available)
      if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
  };
  const bool conditional_extension = has_extension(VK_EXT_CONDITIONAL_RENDERING_EXTENSION_NAME);
  if (conditional_extension) has13.pNext = &has_conditional;  // only query what the device names
  vkGetPhysicalDeviceFeatures2(physical_device_, &has);

  std::string missing;
  auto require = [&](VkBool32 supported, const char* name) {
    if (!supported) missing += std::string(missing.empty() ? "" : ", ") + name;
    return supported == VK_TRUE;
  };
  auto optional = [](VkBool32 supported) { return supported == VK_TRUE; };
  EnabledFeatures& f = features_;
  f.dynamic_rendering = require(has13.dynamicRendering, "dynamicRendering");  // no VkRenderPass
  f.synchronization2 = require(has13.synchronization2, "synchronization2");   // barriers as data
  f.maintenance4 = require(has13.maintenance4, "maintenance4");  // glslc emits LocalSizeId
  f.scalar_block_layout = require(has12.scalarBlockLayout, "scalarBlockLayout");  // C++ structs
  f.host_query_reset = require(has12.hostQueryReset, "hostQueryReset");  // reset timers on host
  f.timeline_semaphore = require(has12.timelineSemaphore, "timelineSemaphore");
  f.independent_blend = require(has.features.independentBlend, "independentBlend");  // WBOIT
  f.fragment_stores_and_atomics =
      require(has.features.fragmentStoresAndAtomics, "fragmentStoresAndAtomics");  // A-buffer
  if (!missing.empty())
    throw std::runtime_error("device '" + info_.name + "' lacks required features: " + missing +
                             "; choose another device with SKYGLASS_DEVICE or update the driver");
  f.shader_float16 = optional(has12.shaderFloat16);
  f.buffer_device_address = optional(has12.bufferDeviceAddress);
  f.shader_int64 = optional(has.features.shaderInt64);
  f.sampler_anisotropy = optional(has.features.samplerAnisotropy);
  f.storage_image_read_without_format = optional(has.features.shaderStorageImageReadWithoutFormat);
  f.storage_image_write_without_format =
      optional(has.features.shaderStorageImageWriteWithoutFormat);
  // Lets the frame graph skip sky work on the GPU when no pixel shows the sky.
  f.conditional_rendering = conditional_extension && optional(has_conditional.conditionalRendering);

  // ...and what we turn on: exactly the features above, nothing else.
  VkPhysicalDeviceVulkan13Features on13{};
  on13.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES;
  on13.dynamicRendering = VK_TRUE;
  on13.synchronization2 = VK_TRUE;
  on13.maintenance4 = VK_TRUE;
  VkPhysicalDeviceVulkan12Features on12{};
  on12.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES;
  on12.pNext = &on13;
  on12.scalarBlockLayout = VK_TRUE;
  on12.hostQueryReset = VK_TRUE;
  on12.timelineSemaphore = VK_TRUE;
  on12.shaderFloat16 = f.shader_float16;
  on12.bufferDeviceAddress = f.buffer_device_address;
  VkPhysicalDeviceFeatures2 on{};
  on.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  on.pNext = &on12;
  on.features.independentBlend = VK_TRUE;
  on.features.fragmentStoresAndAtomics = VK_TRUE;
  on.features.shaderInt64 = f.shader_int64;
  on.features.samplerAnisotropy = f.sampler_anisotropy;
  on.features.shaderStorageImageReadWithoutFormat = f.storage_image_read_without_format;
  on.features.shaderStorageImageWriteWithoutFormat = f.storage_image_write_without_format;
  VkPhysicalDeviceConditionalRenderingFeaturesEXT on_conditional{};
  on_conditional.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_CONDITIONAL_RENDERING_FEATURES_EXT;
  on_conditional.conditionalRendering = VK_TRUE;
  if (f.conditional_rendering) on13.pNext = &on_conditional;

  // Push descriptors: passes push their bindings at record time (engine/core/descriptors.hpp),
  // so no descriptor set can outlive a transient image view.
  std::vector<const char*> required_extensions = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
  for (const std::string& name : options_.device_extensions) required_extensions.push_back(name.c_str());
  for (const char* name : required_extensions) {
    if (!has_extension(name))
      throw std::runtime_error("device '" + info_.name + "' lacks the extension " + name +
                               "; choose another device with SKYGLASS_DEVICE or update the driver");
    device_extensions_.emplace_back(name);
  }
  f.push_descriptor = true;
  if (f.conditional_rendering) {
    required_extensions.push_back(VK_EXT_CONDITIONAL_RENDERING_EXTENSION_NAME);
    device_extensions_.emplace_back(VK_EXT_CONDITIONAL_RENDERING_EXTENSION_NAME);
  }

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{};
  queue.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  queue.queueFamilyIndex = queue_family_;
  queue.queueCount = 1;  // one queue: no cross-queue ownership transfers anywhere
  queue.pQueuePriorities = &priority;

  VkDeviceCreateInfo info{};

  info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  info.pNext = &on;  // features through the pNext chain, so pEnabledFeatures stays null
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  info.enabledExtensionCount = static_cast<uint32_t>(required_extensions.size());
  info.ppEnabledExtensionNames = required_extensions.data();
  vk_check(vkCreateDevice(physical_device_, &info, nullptr, &device_),
           "vkCreateDevice on '" + info_.name + "'");
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
  if (f.conditional_rendering) {
    begin_conditional_rendering_ = reinterpret_cast<PFN_vkCmdBeginConditionalRenderingEXT>(
        vkGetDeviceProcAddr(device_, "vkCmdBeginConditionalRenderingEXT"));
    end_conditional_rendering_ = reinterpret_cast<PFN_vkCmdEndConditionalRenderingEXT>(
        vkGetDeviceProcAddr(device_, "vkCmdEndConditionalRenderingEXT"));
    f.conditional_rendering = begin_conditional_rendering_ != nullptr && end_conditional_rendering_ != nullptr;
  }
}

void Context::cmd_begin_conditional_rendering(VkCommandBuffer cmd, VkBuffer predicate, VkDeviceSize offset) const {
  if (!features_.conditional_rendering)
    throw std::logic_error("conditional rendering is not enabled on '" + info_.name +
                           "' (VK_EXT_conditional_rendering): check Context::features().conditional_rendering");
  VkConditionalRenderingBeginInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_CONDITIONAL_RENDERING_BEGIN_INFO_EXT;
  info.buffer = predicate;
  info.offset = offset;
  begin_conditional_rendering_(cmd, &info);
}

void Context::cmd_end_conditional_rendering(VkCommandBuffer cmd) const {
  if (!features_.conditional_rendering)
    throw std::logic_error("conditional rendering is not enabled on '" + info_.name + "'");
  end_conditional_rendering_(cmd);
}

void Context::create_pipeline_cache() {
  std::string warning;
  const std::vector<std::byte> data =
      load_pipeline_cache_file(options_.pipeline_cache_path, properties_, warning);
  if (!warning.empty()) std::fprintf(stderr, "[skyglass] warning: %s\n", warning.c_str());
  VkPipelineCacheCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO;
  info.initialDataSize = data.size();
  info.pInitialData = data.empty() ? nullptr : data.data();
  vk_check(vkCreatePipelineCache(device_, &info, nullptr, &pipeline_cache_),
           "vkCreatePipelineCache");
}

void Context::save_pipeline_cache() {
  if (options_.pipeline_cache_path.empty() || !pipeline_cache_) return;
  size_t size = 0;
  vk_check(vkGetPipelineCacheData(device_, pipeline_cache_, &size, nullptr),
           "vkGetPipelineCacheData");
  std::vector<std::byte> data(size);
  vk_check(vkGetPipelineCacheData(device_, pipeline_cache_, &size, data.data()),
           "vkGetPipelineCacheData");
  data.resize(size);
  write_file_atomically(options_.pipeline_cache_path, data);
}

VkCommandBuffer Context::begin_commands() {
  if (!device_) throw std::logic_error("Context::begin_commands: a NoDevice context records no commands");
  VkCommandBufferAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  alloc.commandPool = command_pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  vk_check(vkAllocateCommandBuffers(device_, &alloc, &cmd), "vkAllocateCommandBuffers");
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;  // lets the driver skip reuse prep
  const VkResult r = vkBeginCommandBuffer(cmd, &begin);
  if (r != VK_SUCCESS) vkFreeCommandBuffers(device_, command_pool_, 1, &cmd);
  vk_check(r, "vkBeginCommandBuffer");
  return cmd;
}

double Context::submit_and_wait(VkCommandBuffer cmd) {
  if (!device_) throw std::logic_error("Context::submit_and_wait: a NoDevice context executes nothing");
  struct FreeOnExit {  // the buffer goes back to the pool on every path, errors included
    Context& ctx;
    VkCommandBuffer cmd;
    ~FreeOnExit() { vkFreeCommandBuffers(ctx.device_, ctx.command_pool_, 1, &cmd); }
  } free_on_exit{*this, cmd};

  vk_check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
  VkCommandBufferSubmitInfo cmd_info{};
  cmd_info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO;
  cmd_info.commandBuffer = cmd;
  VkSubmitInfo2 submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd_info;
  const WallClock clock;
  vk_check(vkQueueSubmit2(queue_, 1, &submit, fence_), "vkQueueSubmit2");
  vk_check(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  const double ms = clock.elapsed_ms();
  vk_check(vkResetFences(device_, 1, &fence_), "vkResetFences");
  validation_->throw_if_fatal();
  return ms;
}

double Context::immediate(const std::function<void(VkCommandBuffer)>& record) {
  if (!device_) return 0.0;  // NoDevice: uploads and one-shot work have nothing to run on
  VkCommandBuffer cmd = begin_commands();
  try {
    record(cmd);
  } catch (...) {
    vkFreeCommandBuffers(device_, command_pool_, 1, &cmd);  // a recording buffer may be freed
    throw;
  }
  return submit_and_wait(cmd);
}

void Context::set_debug_name(VkObjectType type, uint64_t handle, const std::string& name) {
  if (!set_object_name_ || handle == 0 || name.empty()) return;
  VkDebugUtilsObjectNameInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT;
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name.c_str();
  set_object_name_(device_, &info);
}

}  // namespace skyglass::core
