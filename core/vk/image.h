#pragma once
// A 2D device image used as a render target, with a view and a readback path.
#include <vulkan/vulkan.h>

#include "vk/buffer.h"

namespace occam::vk {

class Image2D {
 public:
  Image2D(const Context& context, uint32_t width, uint32_t height, VkFormat format,
          VkImageUsageFlags usage);
  ~Image2D();
  Image2D(const Image2D&) = delete;
  Image2D& operator=(const Image2D&) = delete;

  VkImage handle() const { return image_; }
  VkImageView view() const { return view_; }
  VkFormat format() const { return format_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  VkImageAspectFlags aspect() const { return aspect_; }
  VkDeviceSize texel_bytes() const;

  // Records a copy of the whole image, in TRANSFER_SRC_OPTIMAL layout, into `buffer`.
  void record_copy_to(VkCommandBuffer cmd, const Buffer& buffer) const;

 private:
  VkDevice device_;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkFormat format_;
  uint32_t width_, height_;
  VkImageAspectFlags aspect_;
};

// One layout transition with synchronization2 barriers covering all commands: simple and correct;
// the capture pass is one draw, so finer stage masks would buy nothing.
void transition(VkCommandBuffer cmd, const Image2D& image, VkImageLayout from, VkImageLayout to);

}  // namespace occam::vk
