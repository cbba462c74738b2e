#pragma once
// One descriptor set of buffers at bindings 0..n-1, with its layout and pool. Kernels and the
// capture pipeline both bind their inputs this way; binding 0 is the camera block by convention.
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

namespace occam::vk {

class Buffer;

class BufferDescriptorSet {
 public:
  BufferDescriptorSet(VkDevice device, std::vector<VkDescriptorType> bindings,
                      VkShaderStageFlags stages);
  ~BufferDescriptorSet();
  BufferDescriptorSet(const BufferDescriptorSet&) = delete;
  BufferDescriptorSet& operator=(const BufferDescriptorSet&) = delete;

  VkDescriptorSetLayout layout() const { return layout_; }
  VkDescriptorSet set() const { return set_; }
  // Points binding i at buffers[i]. Call only while no submitted work uses the set.
  void update(std::span<const Buffer* const> buffers);

 private:
  VkDevice device_;
  std::vector<VkDescriptorType> bindings_;
  VkDescriptorSetLayout layout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace occam::vk
