#pragma once
// SPIR-V kernels compiled at build time, loaded by name: "capture.vert.pinhole" reads
// capture.vert.pinhole.spv from the SPIR-V folder.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace occam::vk {

// OCCAM_SPIRV_DIR in the environment, else spirv/ in the run-time data folder
// (util/runtime_files.h).
std::filesystem::path spirv_directory();
bool spirv_exists(const std::string& name);
std::vector<uint32_t> load_spirv(const std::string& name);

// RAII shader module.
class ShaderModule {
 public:
  ShaderModule(VkDevice device, const std::string& name);
  ~ShaderModule();
  ShaderModule(const ShaderModule&) = delete;
  ShaderModule& operator=(const ShaderModule&) = delete;
  VkShaderModule handle() const { return module_; }

 private:
  VkDevice device_;
  VkShaderModule module_ = VK_NULL_HANDLE;
};

}  // namespace occam::vk
