#pragma once
#include <string>

#include <vulkan/vulkan.h>

#include "util/error.h"

namespace occam::vk {

const char* result_name(VkResult result);

inline void check(VkResult result, const char* what) {
  if (result != VK_SUCCESS)
    throw Error(std::string("Vulkan: ") + what + " failed: " + result_name(result));
}

}  // namespace occam::vk
