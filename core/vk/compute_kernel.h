#pragma once
// A compute pipeline from a named SPIR-V kernel whose inputs are buffers at bindings 0..n-1 and
// an optional push-constant block.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/descriptors.h"

namespace occam::vk {

class Context;
class Buffer;

// One of a kernel's specialization constants: its constant_id and its 32-bit value.
struct SpecializationConstant {
  uint32_t id;
  uint32_t value;
};
// values[i] as constant i (a camera's Camera::shader_constants).
std::vector<SpecializationConstant> numbered_constants(std::span<const uint32_t> values);

class ComputeKernel {
 public:
  // The constants a kernel is not given keep the defaults its shader declares.
  ComputeKernel(const Context& context, const std::string& spirv_name,
                std::vector<VkDescriptorType> bindings, uint32_t push_constant_bytes = 0,
                std::span<const SpecializationConstant> constants = {});
  ~ComputeKernel();
  ComputeKernel(const ComputeKernel&) = delete;
  ComputeKernel& operator=(const ComputeKernel&) = delete;

  // Binds `buffers`, pushes `push` and records a dispatch, followed by a barrier that makes its
  // writes visible to later commands and to the host.
  void record(VkCommandBuffer cmd, std::span<const Buffer* const> buffers, uint32_t groups_x,
              uint32_t groups_y = 1, uint32_t groups_z = 1, const void* push = nullptr);

  const std::string& name() const { return name_; }

 private:
  VkDevice device_;
  std::string name_;
  uint32_t push_bytes_;
  std::unique_ptr<BufferDescriptorSet> descriptors_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

// Inserts a full memory barrier: earlier writes become visible to later commands and the host.
void record_full_barrier(VkCommandBuffer cmd);

}  // namespace occam::vk
