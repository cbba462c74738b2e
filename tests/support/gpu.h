#pragma once
// Shared Vulkan context for GPU tests. Without a device a test is skipped, unless
// OCCAM_REQUIRE_VULKAN=1 (CI sets it), where it fails. Validation is on unless
// OCCAM_VALIDATION=0, and GpuTest fails any test during which the layer said anything.
#include <gtest/gtest.h>

#include "vk/context.h"

namespace occam::testing {

// The process-wide context, or nullptr (with the reason in *why) when none could be made.
vk::Context* shared_context(std::string* why);
bool vulkan_required();

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  vk::Context& context() { return *context_; }

 private:
  vk::Context* context_ = nullptr;
  size_t messages_before_ = 0;
};

}  // namespace occam::testing
