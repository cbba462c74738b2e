#include "vk/descriptors.h"

#include <fmt/format.h>

#include "vk/buffer.h"
#include "vk/check.h"

namespace occam::vk {

BufferDescriptorSet::BufferDescriptorSet(VkDevice device, std::vector<VkDescriptorType> bindings,
                                         VkShaderStageFlags stages)
    : device_(device), bindings_(std::move(bindings)) {
  std::vector<VkDescriptorSetLayoutBinding> layout_bindings;
  std::vector<VkDescriptorPoolSize> sizes;
  for (uint32_t i = 0; i < bindings_.size(); ++i) {
    layout_bindings.push_back({i, bindings_[i], 1, stages, nullptr});
    sizes.push_back({bindings_[i], 1});
  }
  VkDescriptorSetLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  layout_info.bindingCount = uint32_t(layout_bindings.size());
  layout_info.pBindings = layout_bindings.data();
  check(vkCreateDescriptorSetLayout(device_, &layout_info, nullptr, &layout_),
        "vkCreateDescriptorSetLayout");
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = uint32_t(sizes.size());
  pool_info.pPoolSizes = sizes.data();
  check(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool_), "vkCreateDescriptorPool");
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool_;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &layout_;
  check(vkAllocateDescriptorSets(device_, &alloc, &set_), "vkAllocateDescriptorSets");
}

BufferDescriptorSet::~BufferDescriptorSet() {
  if (pool_) vkDestroyDescriptorPool(device_, pool_, nullptr);
  if (layout_) vkDestroyDescriptorSetLayout(device_, layout_, nullptr);
}

void BufferDescriptorSet::update(std::span<const Buffer* const> buffers) {
  if (buffers.size() != bindings_.size())
    throw Error(fmt::format("descriptor set has {} bindings but {} buffers were given",
                            bindings_.size(), buffers.size()));
  std::vector<VkDescriptorBufferInfo> infos(buffers.size());
  std::vector<VkWriteDescriptorSet> writes(buffers.size());
  for (uint32_t i = 0; i < buffers.size(); ++i) {
    infos[i] = {buffers[i]->handle(), 0, VK_WHOLE_SIZE};
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set_;
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = bindings_[i];
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device_, uint32_t(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace occam::vk
