#pragma once
// One image barrier (synchronization2) between two states of an image: the engine's raster
// passes, its hand-over to volshadow and its little frame graph all go through this.

#include <vulkan/vulkan_core.h>

#include "volshadow/frame_plan.hpp"

namespace host {

/// Every access that writes (the source access a barrier must make available).
inline constexpr VkAccessFlags2 kWriteAccesses =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

/// `image` (every level and layer, aspects of `format`) from `from` to `to`: the writes of
/// `from` made visible to `to`'s accesses, and the layout changed.
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkFormat format,
                  const volshadow::ImageState& from, const volshadow::ImageState& to);

}  // namespace host
