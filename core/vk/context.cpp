#include "vk/context.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>

#include <dlfcn.h>

#include <fmt/format.h>

#include "util/suggest.h"
#include "vk/check.h"

namespace occam::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL debug_callback(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                              VkDebugUtilsMessageTypeFlagsEXT,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                              void* user) {
  static_cast<Context*>(user)->on_message(data && data->pMessage ? data->pMessage : "(no text)");
  return VK_FALSE;
}

bool env_flag(const char* name) {
  const char* v = std::getenv(name);
  return v && *v && std::strcmp(v, "0") != 0;
}

}  // namespace

ContextOptions ContextOptions::from_environment() {
  ContextOptions o;
  o.validation = env_flag("OCCAM_VALIDATION");
  if (const char* d = std::getenv("OCCAM_DEVICE")) o.device_name = d;
  return o;
}

Context::Context(const ContextOptions& options) : options_(options) {
  try {
    create_instance();
    pick_physical_device(options.device_name);
    create_device();
  } catch (...) {
    release();
    throw;
  }
}

Context::~Context() {
  release();
}

void Context::release() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    if (command_pool_) vkDestroyCommandPool(device_, command_pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
  }
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
  instance_ = VK_NULL_HANDLE;
}

void Context::on_message(const char* text) {
  ++message_count_;
  std::lock_guard lock(messages_mutex_);
  messages_.emplace_back(text);
  fmt::print(stderr, "vulkan: {}\n", text);
}

std::vector<std::string> Context::messages() const {
  std::lock_guard lock(messages_mutex_);
  return messages_;
}

void Context::create_instance() {
  uint32_t layer_count = 0;
  vkEnumerateInstanceLayerProperties(&layer_count, nullptr);
  std::vector<VkLayerProperties> layers(layer_count);
  vkEnumerateInstanceLayerProperties(&layer_count, layers.data());
  const bool have_validation = std::any_of(
      layers.begin(), layers.end(),
      [](const VkLayerProperties& l) { return std::strcmp(l.layerName, kValidationLayer) == 0; });
  if (options_.validation && !have_validation)
    throw Error(
        "Vulkan validation was asked for (OCCAM_VALIDATION) but VK_LAYER_KHRONOS_validation is not "
        "installed "
        "(Debian package vulkan-validationlayers)");
  validation_ = options_.validation;

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "occam";
  app.apiVersion = VK_API_VERSION_1_3;
  std::vector<const char*> enabled_layers, extensions;
  if (validation_) {
    enabled_layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  VkDebugUtilsMessengerCreateInfoEXT messenger_info{
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                   VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = debug_callback;
  messenger_info.pUserData = this;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  info.enabledLayerCount = uint32_t(enabled_layers.size());
  info.ppEnabledLayerNames = enabled_layers.data();
  info.enabledExtensionCount = uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  if (validation_) info.pNext = &messenger_info;  // also catches messages from instance creation
  const VkResult r = vkCreateInstance(&info, nullptr, &instance_);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw Error(
        "no Vulkan 1.3 driver found: install mesa-vulkan-drivers (lavapipe) or a GPU driver");
  check(r, "vkCreateInstance");
#ifdef OCCAM_SANITIZE
  // Keep lavapipe mapped after vkDestroyInstance so LeakSanitizer can name (and the suppression
  // file can match) the driver's own allocations.
  dlopen("libvulkan_lvp.so", RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
#endif
  if (validation_) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    check(create ? create(instance_, &messenger_info, nullptr, &messenger_)
                 : VK_ERROR_EXTENSION_NOT_PRESENT,
          "vkCreateDebugUtilsMessengerEXT");
  }
}

std::vector<std::string> device_names(VkInstance instance) {
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(instance, &count, devices.data());
  std::vector<std::string> names;
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    names.emplace_back(p.deviceName);
  }
  return names;
}

size_t choose_device(const std::vector<std::string>& names, const std::string& wanted) {
  const auto find = [&](const std::string& needle) -> std::optional<size_t> {
    for (size_t i = 0; i < names.size(); ++i)
      if (lowercase(names[i]).find(lowercase(needle)) != std::string::npos) return i;
    return std::nullopt;
  };
  if (wanted.empty()) return find("llvmpipe").value_or(0);
  if (const auto i = find(wanted)) return *i;
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + ("'" + n + "'");
  throw Error(fmt::format("no Vulkan device matches '{}' (OCCAM_DEVICE or --device); available: {}",
                          wanted, list));
}

void Context::pick_physical_device(const std::string& wanted) {
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance_, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(instance_, &count, devices.data());
  if (devices.empty())
    throw Error("no Vulkan device found: install mesa-vulkan-drivers (lavapipe) or a GPU driver");

  physical_ = devices[choose_device(device_names(instance_), wanted)];
  vkGetPhysicalDeviceProperties(physical_, &properties_);
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
  device_name_ = properties_.deviceName;
  if (properties_.apiVersion < VK_API_VERSION_1_3)
    throw Error(fmt::format("Vulkan device '{}' supports only Vulkan {}.{}; occam needs 1.3",
                            device_name_, VK_API_VERSION_MAJOR(properties_.apiVersion),
                            VK_API_VERSION_MINOR(properties_.apiVersion)));
}

void Context::create_device() {
  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &family_count, families.data());
  const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  auto it = std::find_if(families.begin(), families.end(), [&](const VkQueueFamilyProperties& f) {
    return (f.queueFlags & needed) == needed && f.timestampValidBits > 0;
  });
  if (it == families.end())
    throw Error(fmt::format("Vulkan device '{}' has no graphics+compute queue with timestamps",
                            device_name_));
  queue_family_ = uint32_t(it - families.begin());

  // Ask only for what the device has; a kernel that needs more fails at pipeline creation with a
  // validation message rather than here.
  VkPhysicalDeviceVulkan13Features supported13{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 supported{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &supported13};
  vkGetPhysicalDeviceFeatures2(physical_, &supported);
  if (!supported13.dynamicRendering || !supported13.synchronization2)
    throw Error(
        fmt::format("Vulkan device '{}' lacks dynamicRendering or synchronization2", device_name_));

  VkPhysicalDeviceVulkan13Features enable13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  enable13.dynamicRendering = VK_TRUE;
  enable13.synchronization2 = VK_TRUE;
  enable13.maintenance4 = supported13.maintenance4;
  VkPhysicalDeviceFeatures2 enable{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &enable13};
  enable.features.shaderFloat64 = supported.features.shaderFloat64;
  enable.features.geometryShader =
      supported.features.geometryShader;  // gl_PrimitiveID in fragments
  enable.features.tessellationShader = supported.features.tessellationShader;
  enable.features.shaderClipDistance = supported.features.shaderClipDistance;
  enable.features.fragmentStoresAndAtomics = supported.features.fragmentStoresAndAtomics;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &enable};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  check(vkCreateDevice(physical_, &info, nullptr, &device_), "vkCreateDevice");
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = queue_family_;
  check(vkCreateCommandPool(device_, &pool_info, nullptr, &command_pool_), "vkCreateCommandPool");
}

std::string Context::driver_version() const {
  return fmt::format("{} (Vulkan {}.{}.{}, driver 0x{:x})", device_name_,
                     VK_API_VERSION_MAJOR(properties_.apiVersion),
                     VK_API_VERSION_MINOR(properties_.apiVersion),
                     VK_API_VERSION_PATCH(properties_.apiVersion), properties_.driverVersion);
}

uint32_t Context::memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                              VkMemoryPropertyFlags preferred) const {
  int fallback = -1;
  for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
    if (!(type_bits & (1u << i))) continue;
    const VkMemoryPropertyFlags flags = memory_.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (fallback < 0) fallback = int(i);
  }
  if (fallback < 0)
    throw Error(fmt::format("Vulkan device '{}' has no memory type with flags 0x{:x}", device_name_,
                            required));
  return uint32_t(fallback);
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = command_pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd;
  check(vkAllocateCommandBuffers(device_, &alloc, &cmd), "vkAllocateCommandBuffers");
  VkFence fence = VK_NULL_HANDLE;
  try {
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
    record(cmd);
    check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    check(vkCreateFence(device_, &fence_info, nullptr, &fence), "vkCreateFence");
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    check(vkQueueSubmit(queue_, 1, &submit, fence), "vkQueueSubmit");
    check(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  } catch (...) {
    if (fence) vkDestroyFence(device_, fence, nullptr);
    vkFreeCommandBuffers(device_, command_pool_, 1, &cmd);
    throw;
  }
  vkDestroyFence(device_, fence, nullptr);
  vkFreeCommandBuffers(device_, command_pool_, 1, &cmd);
}

}  // namespace occam::vk
