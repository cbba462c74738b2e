#pragma once
// A headless Vulkan instance and device: no window, no swapchain. One queue that does graphics,
// compute and transfer, which every implementation occam targets has.
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace occam::vk {

struct ContextOptions {
  // Khronos validation layer plus a debug-utils messenger that counts what it says.
  bool validation = false;
  // Substring of the device name to pick (case-insensitive). Empty: prefer lavapipe ("llvmpipe"),
  // else the first device.
  std::string device_name;

  // OCCAM_VALIDATION=1 turns validation on; OCCAM_DEVICE=<name> picks the device.
  static ContextOptions from_environment();
};

// The names of the instance's physical devices, in enumeration order.
std::vector<std::string> device_names(VkInstance instance);
// The device a Context picks among `names`: the first whose name contains `wanted`
// (case-insensitive); without `wanted` the first lavapipe ("llvmpipe"), else the first. Throws
// when `wanted` matches none, listing the names.
size_t choose_device(const std::vector<std::string>& names, const std::string& wanted);

class Context {
 public:
  explicit Context(const ContextOptions& options = ContextOptions::from_environment());
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  const std::string& device_name() const { return device_name_; }
  std::string driver_version() const;
  const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
  bool validation_enabled() const { return validation_; }

  // Warnings and errors from the validation layer and the driver since creation.
  size_t message_count() const { return message_count_.load(); }
  std::vector<std::string> messages() const;

  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                       VkMemoryPropertyFlags preferred) const;

  // Records into a fresh primary command buffer, submits it, and waits for the GPU.
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const;

  // Internal: the debug messenger's sink.
  void on_message(const char* text);

 private:
  void create_instance();
  void pick_physical_device(const std::string& wanted);
  void create_device();
  void release();

  ContextOptions options_;
  bool validation_ = false;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  std::string device_name_;
  std::atomic<size_t> message_count_{0};
  mutable std::mutex messages_mutex_;
  std::vector<std::string> messages_;
};

}  // namespace occam::vk
