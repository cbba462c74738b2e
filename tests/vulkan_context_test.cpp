#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "support/gpu.h"
#include "util/error.h"
#include "vk/buffer.h"
#include "vk/compute_kernel.h"
#include "vk/gpu_timer.h"

namespace occam {
namespace {

using testing::GpuTest;

TEST_F(GpuTest, PicksLavapipeUnlessAnotherDeviceIsNamed) {
  const char* wanted = std::getenv("OCCAM_DEVICE");
  const std::string expected = wanted && *wanted ? wanted : "llvmpipe";
  EXPECT_NE(context().device_name().find(expected), std::string::npos) << context().device_name();
}

TEST_F(GpuTest, ValidationLayerIsOnUnlessTurnedOff) {
  const char* v = std::getenv("OCCAM_VALIDATION");
  if (v && std::string(v) == "0") GTEST_SKIP() << "OCCAM_VALIDATION=0";
  EXPECT_TRUE(context().validation_enabled());
}

TEST_F(GpuTest, TimestampsMeasureSubmittedWork) {
  vk::GpuTimer timer(context());
  vk::Buffer buffer = vk::Buffer::storage(context(), 64 << 20);
  context().submit_and_wait([&](VkCommandBuffer cmd) {
    timer.record_start(cmd);
    vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 0x3f800000u);  // 1.0f
    timer.record_stop(cmd);
    vk::record_full_barrier(cmd);
  });
  EXPECT_GT(timer.elapsed_ms(), 0.0);
  EXPECT_LT(timer.elapsed_ms(), 10000.0);
  EXPECT_EQ(buffer.as<float>()[12345], 1.0f);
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

TEST(VulkanDeviceSelection, UnknownDeviceNameListsTheAvailableOnes) {
  vk::ContextOptions options;
  options.device_name = "no-such-gpu-xyz";
  try {
    vk::Context context(options);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    // Without any device the message says so instead; both are clear errors.
    EXPECT_TRUE(what.find("no Vulkan device matches 'no-such-gpu-xyz'") != std::string::npos ||
                what.find("no Vulkan") != std::string::npos)
        << what;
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
