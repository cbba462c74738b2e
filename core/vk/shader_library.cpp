#include "vk/shader_library.h"

#include <cstdlib>
#include <fstream>

#include <fmt/format.h>

#include "util/runtime_files.h"
#include "vk/check.h"

namespace occam::vk {

std::filesystem::path spirv_directory() {
  if (const char* dir = std::getenv("OCCAM_SPIRV_DIR")) return dir;
  return runtime_file("spirv");
}

bool spirv_exists(const std::string& name) {
  return std::filesystem::is_regular_file(spirv_directory() / (name + ".spv"));
}

std::vector<uint32_t> load_spirv(const std::string& name) {
  const std::filesystem::path path = spirv_directory() / (name + ".spv");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(fmt::format("no compiled kernel '{}' (looked for {})", name, path.string()));
  const auto bytes = size_t(in.tellg());
  if (bytes == 0 || bytes % 4 != 0) throw Error(SourceLocation{path.string()}, "not a SPIR-V file");
  std::vector<uint32_t> words(bytes / 4);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(words.data()), std::streamsize(bytes));
  if (words[0] != 0x07230203u)
    throw Error(SourceLocation{path.string()}, "not a SPIR-V file (bad magic number)");
  return words;
}

ShaderModule::ShaderModule(VkDevice device, const std::string& name) : device_(device) {
  const std::vector<uint32_t> code = load_spirv(name);
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = code.size() * 4;
  info.pCode = code.data();
  check(vkCreateShaderModule(device_, &info, nullptr, &module_), "vkCreateShaderModule");
}

ShaderModule::~ShaderModule() {
  if (module_) vkDestroyShaderModule(device_, module_, nullptr);
}

}  // namespace occam::vk
