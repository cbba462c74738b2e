#include "support/camera_kernel.h"

#include <array>
#include <string>

#include "vk/buffer.h"
#include "vk/compute_kernel.h"

namespace occam::testing {

std::vector<device::CameraAnswer> run_camera_kernel(const vk::Context& context,
                                                    const Camera<float>& camera,
                                                    std::span<const device::CameraCase> cases) {
  const auto block = camera.pack_std140();
  vk::Buffer uniform = vk::Buffer::uniform(context, block.size());
  uniform.write(block.data(), block.size());
  vk::Buffer in = vk::Buffer::storage_from(context, cases);
  vk::Buffer out = vk::Buffer::storage(context, cases.size() * sizeof(device::CameraAnswer));
  std::vector<VkDescriptorType> types(device::kContractBindings, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  types[device::kCameraBinding] = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  vk::ComputeKernel kernel(context, "camera_contract.comp." + std::string(camera.name()), types,
                           sizeof(uint32_t), vk::numbered_constants(camera.shader_constants()));
  const uint32_t count = uint32_t(cases.size());
  std::array<const vk::Buffer*, device::kContractBindings> buffers{};
  buffers[device::kCameraBinding] = &uniform;
  buffers[device::kContractCases] = &in;
  buffers[device::kContractAnswers] = &out;
  context.submit_and_wait(
      [&](VkCommandBuffer cmd) { kernel.record(cmd, buffers, (count + 63) / 64, 1, 1, &count); });
  const auto answers = out.as<device::CameraAnswer>().first(cases.size());
  return {answers.begin(), answers.end()};
}

}  // namespace occam::testing
