#include "support/gpu.h"

#include <cstdlib>
#include <cstring>
#include <memory>

namespace occam::testing {

bool vulkan_required() {
  const char* v = std::getenv("OCCAM_REQUIRE_VULKAN");
  return v && std::strcmp(v, "0") != 0 && *v;
}

vk::Context* shared_context(std::string* why) {
  static std::string failure;
  static std::unique_ptr<vk::Context> context = [] {
    vk::ContextOptions options = vk::ContextOptions::from_environment();
    const char* v = std::getenv("OCCAM_VALIDATION");
    options.validation = !(v && std::strcmp(v, "0") == 0);
    try {
      return std::make_unique<vk::Context>(options);
    } catch (const std::exception& e) {
      failure = e.what();
      return std::unique_ptr<vk::Context>();
    }
  }();
  if (!context && why) *why = failure;
  return context.get();
}

void GpuTest::SetUp() {
  std::string why;
  context_ = shared_context(&why);
  if (!context_) {
    if (vulkan_required()) FAIL() << "OCCAM_REQUIRE_VULKAN=1 but no Vulkan context: " << why;
    GTEST_SKIP() << "no Vulkan device: " << why;
  }
  messages_before_ = context_->message_count();
}

void GpuTest::TearDown() {
  if (!context_) return;
  const auto messages = context_->messages();
  EXPECT_EQ(context_->message_count(), messages_before_)
      << "validation messages during the test; the last: "
      << (messages.empty() ? "" : messages.back());
}

}  // namespace occam::testing
