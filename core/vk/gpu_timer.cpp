#include "vk/gpu_timer.h"

#include <cstdint>

#include "vk/check.h"
#include "vk/context.h"

namespace occam::vk {

GpuTimer::GpuTimer(const Context& context)
    : device_(context.device()), period_ns_(context.limits().timestampPeriod) {
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = 2;
  check(vkCreateQueryPool(device_, &info, nullptr, &pool_), "vkCreateQueryPool");
}

GpuTimer::~GpuTimer() {
  if (pool_) vkDestroyQueryPool(device_, pool_, nullptr);
}

void GpuTimer::record_start(VkCommandBuffer cmd) {
  vkCmdResetQueryPool(cmd, pool_, 0, 2);
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 0);
}

void GpuTimer::record_stop(VkCommandBuffer cmd) {
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 1);
}

double GpuTimer::elapsed_ms() const {
  uint64_t ticks[2] = {0, 0};
  check(vkGetQueryPoolResults(device_, pool_, 0, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
        "vkGetQueryPoolResults");
  return double(ticks[1] - ticks[0]) * period_ns_ * 1e-6;
}

}  // namespace occam::vk
