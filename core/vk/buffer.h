#pragma once
// A buffer in host-visible memory, mapped for its whole life. On lavapipe all memory is host
// memory; on a discrete GPU the host-visible, device-local heap (resizable BAR) is preferred.
#include <cstring>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

namespace occam::vk {

class Context;

class Buffer {
 public:
  Buffer() = default;
  Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage);
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  static Buffer storage(const Context& context, VkDeviceSize size);
  static Buffer uniform(const Context& context, VkDeviceSize size);

  template <typename T>
  static Buffer storage_from(const Context& context, std::span<const T> data) {
    Buffer b = storage(context, std::max<VkDeviceSize>(sizeof(T), data.size_bytes()));
    std::memcpy(b.mapped_, data.data(), data.size_bytes());
    return b;
  }

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* data() const { return mapped_; }
  template <typename T>
  std::span<T> as() const {
    return {static_cast<T*>(mapped_), size_t(size_ / sizeof(T))};
  }
  void write(const void* src, size_t bytes, size_t offset = 0);

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

}  // namespace occam::vk
