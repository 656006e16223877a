#include "frame_slot.hpp"

#include <cstdint>

#include "check.hpp"
#include "raster_passes.hpp"

namespace host {

namespace {

constexpr VkImageUsageFlags kRadianceUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                             VK_IMAGE_USAGE_SAMPLED_BIT |
                                             VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
constexpr VkImageUsageFlags kDepthUsage =
    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
constexpr VkDeviceSize kSurfaceTexelBytes = 8;       // kSurfaceFormat
constexpr VkDeviceSize kVolumetricsTexelBytes = 16;  // kVolumetricsFormat

}  // namespace

FrameSlot::FrameSlot(VkDevice vkDevice, VkPhysicalDevice physical, VkCommandPool pool,
                     uint32_t width, uint32_t height, uint32_t shadowSize, uint32_t shadowLayers)
    : device(vkDevice),
      depth(vkDevice, physical, {width, height, kCameraDepthFormat, kDepthUsage}),
      shadowMap(vkDevice, physical,
                {.width = shadowSize,
                 .height = shadowSize,
                 .format = kShadowFormat,
                 .usage = kDepthUsage,
                 .layers = shadowLayers,
                 .arrayView = true}),
      surface(vkDevice, physical, {width, height, kSurfaceFormat, kRadianceUsage}),
      scatter(vkDevice, physical, {width, height, kVolumetricsFormat, kRadianceUsage}),
      transmittance(vkDevice, physical, {width, height, kVolumetricsFormat, kRadianceUsage}),
      lighting(vkDevice, physical, sizeof(Lighting), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT),
      surfacePixels(vkDevice, physical, kSurfaceTexelBytes * width * height,
                    VK_BUFFER_USAGE_TRANSFER_DST_BIT),
      scatterPixels(vkDevice, physical, kVolumetricsTexelBytes * width * height,
                    VK_BUFFER_USAGE_TRANSFER_DST_BIT),
      transmittancePixels(vkDevice, physical, kVolumetricsTexelBytes * width * height,
                          VK_BUFFER_USAGE_TRANSFER_DST_BIT),
      graph(vkDevice, physical) {
    VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocate.commandPool = pool;
    allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocate.commandBufferCount = 1;
    HOST_VK(vkAllocateCommandBuffers(device, &allocate, &commands));
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    HOST_VK(vkCreateFence(device, &fence, nullptr, &done));
}

FrameSlot::~FrameSlot() {
    vkDestroyFence(device, done, nullptr);
}

void FrameSlot::wait() const {
    HOST_VK(vkWaitForFences(device, 1, &done, VK_TRUE, UINT64_MAX));
}

}  // namespace host
