#include "vk/compute_kernel.h"

#include "vk/buffer.h"
#include "vk/check.h"
#include "vk/context.h"
#include "vk/shader_library.h"

namespace occam::vk {

std::vector<SpecializationConstant> numbered_constants(std::span<const uint32_t> values) {
  std::vector<SpecializationConstant> constants;
  for (uint32_t i = 0; i < values.size(); ++i) constants.push_back({i, values[i]});
  return constants;
}

ComputeKernel::ComputeKernel(const Context& context, const std::string& spirv_name,
                             std::vector<VkDescriptorType> bindings, uint32_t push_constant_bytes,
                             std::span<const SpecializationConstant> constants)
    : device_(context.device()), name_(spirv_name), push_bytes_(push_constant_bytes) {
  ShaderModule module(device_,
                      spirv_name);  // first: a missing kernel throws before anything is made
  descriptors_ = std::make_unique<BufferDescriptorSet>(device_, std::move(bindings),
                                                       VK_SHADER_STAGE_COMPUTE_BIT);
  const VkDescriptorSetLayout set_layout = descriptors_->layout();
  VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes_};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout;
  layout_info.pushConstantRangeCount = push_bytes_ ? 1 : 0;
  layout_info.pPushConstantRanges = &push;
  check(vkCreatePipelineLayout(device_, &layout_info, nullptr, &layout_), "vkCreatePipelineLayout");

  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module.handle();
  info.stage.pName = "main";
  std::vector<VkSpecializationMapEntry> entries;
  std::vector<uint32_t> values;
  for (const SpecializationConstant& c : constants) {
    entries.push_back({c.id, uint32_t(values.size() * sizeof(uint32_t)), sizeof(uint32_t)});
    values.push_back(c.value);
  }
  const VkSpecializationInfo specialization{uint32_t(entries.size()), entries.data(),
                                            values.size() * sizeof(uint32_t), values.data()};
  if (!constants.empty()) info.stage.pSpecializationInfo = &specialization;
  info.layout = layout_;
  check(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_),
        "vkCreateComputePipelines");
}

ComputeKernel::~ComputeKernel() {
  if (pipeline_) vkDestroyPipeline(device_, pipeline_, nullptr);
  if (layout_) vkDestroyPipelineLayout(device_, layout_, nullptr);
}

void ComputeKernel::record(VkCommandBuffer cmd, std::span<const Buffer* const> buffers, uint32_t gx,
                           uint32_t gy, uint32_t gz, const void* push) {
  descriptors_->update(buffers);
  const VkDescriptorSet set = descriptors_->set();
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set, 0, nullptr);
  if (push_bytes_ && push)
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes_, push);
  vkCmdDispatch(cmd, gx, gy, gz);
  record_full_barrier(cmd);
}

void record_full_barrier(VkCommandBuffer cmd) {
  VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  barrier.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
  barrier.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT | VK_PIPELINE_STAGE_2_HOST_BIT;
  barrier.dstAccessMask =
      VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT | VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace occam::vk
