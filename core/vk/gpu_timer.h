#pragma once
// GPU time between two points of a command buffer, from timestamp queries.
#include <vulkan/vulkan.h>

namespace occam::vk {

class Context;

class GpuTimer {
 public:
  explicit GpuTimer(const Context& context);
  ~GpuTimer();
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;

  void record_start(VkCommandBuffer cmd);  // also resets the queries
  void record_stop(VkCommandBuffer cmd);
  // After the submission completed: milliseconds between start and stop.
  double elapsed_ms() const;

 private:
  VkDevice device_;
  double period_ns_;
  VkQueryPool pool_ = VK_NULL_HANDLE;
};

}  // namespace occam::vk
