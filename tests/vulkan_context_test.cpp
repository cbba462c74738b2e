#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "support/gpu.h"
#include "util/error.h"
#include "vk/buffer.h"
#include "vk/compute_kernel.h"

namespace occam {
namespace {

using testing::GpuTest;

TEST(VulkanDeviceSelection, PrefersTheNamedDeviceThenLavapipeThenTheFirst) {
  const std::vector<std::string> gpu_first = {"NVIDIA H100 80GB HBM3", "llvmpipe (LLVM 15.0.6)"};
  EXPECT_EQ(vk::choose_device(gpu_first, ""), 1u);
  EXPECT_EQ(vk::choose_device(gpu_first, "nvidia"), 0u);  // case-insensitive substring
  EXPECT_EQ(vk::choose_device(gpu_first, "LLVMPIPE"), 1u);
  EXPECT_EQ(vk::choose_device({"AMD Radeon", "Intel Arc"}, ""), 0u);
  EXPECT_EQ(vk::choose_device({"AMD Radeon", "Intel Arc"}, "arc"), 1u);
}

TEST(VulkanDeviceSelection, UnknownDeviceNameListsTheAvailableOnes) {
  try {
    vk::choose_device({"NVIDIA H100", "llvmpipe (LLVM 15.0.6)"}, "no-such-gpu-xyz");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "no Vulkan device matches 'no-such-gpu-xyz' (OCCAM_DEVICE or --device); "
                 "available: 'NVIDIA H100', 'llvmpipe (LLVM 15.0.6)'");
  }
}

TEST_F(GpuTest, PicksTheDeviceTheSelectionRuleChooses) {
  // Whatever devices this machine has: the context holds the one choose_device names.
  const std::vector<std::string> names = vk::device_names(context().instance());
  ASSERT_FALSE(names.empty());
  const char* wanted = std::getenv("OCCAM_DEVICE");
  EXPECT_EQ(context().device_name(), names[vk::choose_device(names, wanted ? wanted : "")]);
}

TEST_F(GpuTest, ValidationLayerIsOnUnlessTurnedOff) {
  const char* v = std::getenv("OCCAM_VALIDATION");
  if (v && std::string(v) == "0") GTEST_SKIP() << "OCCAM_VALIDATION=0";
  EXPECT_TRUE(context().validation_enabled());
}

TEST_F(GpuTest, OversizedStorageBufferIsAClearError) {
  const VkDeviceSize too_big = VkDeviceSize(context().limits().maxStorageBufferRange) + 1;
  try {
    vk::Buffer::storage(context(), too_big);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the device's limit"), std::string::npos)
        << e.what();
  }
}

TEST(VulkanDeviceSelection, AContextForAnUnknownDeviceIsAClearError) {
  std::string why;
  if (!testing::shared_context(&why)) {
    if (testing::vulkan_required()) FAIL() << why;
    GTEST_SKIP() << why;
  }
  vk::ContextOptions options;
  options.device_name = "no-such-gpu-xyz";
  try {
    vk::Context context(options);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no Vulkan device matches 'no-such-gpu-xyz'"),
              std::string::npos)
        << e.what();
  }
}

TEST(VulkanKernels, MissingKernelNameIsAClearError) {
  std::string why;
  vk::Context* context = testing::shared_context(&why);
  if (!context) GTEST_SKIP() << why;
  try {
    vk::ComputeKernel kernel(*context, "no_such_kernel", {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no compiled kernel 'no_such_kernel'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace occam
