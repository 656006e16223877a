#pragma once
// Buffers and images with their memory: the engine's few GPU objects. Buffers are host
// visible and mapped (vertices, uniforms, read-back); images live in device memory.

#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan_core.h>

#include "volshadow/frame_plan.hpp"

namespace host {

class Buffer {
public:
    Buffer(VkDevice device, VkPhysicalDevice physical, VkDeviceSize bytes,
           VkBufferUsageFlags usage);
    ~Buffer();
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize bytes() const { return bytes_; }
    void* mapped() const { return mapped_; }

private:
    VkDevice device_;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize bytes_;
    void* mapped_ = nullptr;
};

struct ImageInfo {
    uint32_t width = 1;
    uint32_t height = 1;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageUsageFlags usage = 0;
    uint32_t layers = 1;
    uint32_t mipLevels = 1;
    bool cube = false;
    bool arrayView = false;  ///< also a 2D_ARRAY view of every layer, whatever their count
};

/// A 2D image (several layers and levels allowed), a view of the whole and, when it has
/// several subresources, a 2D view of each (index level * layers + layer).
class Image {
public:
    Image(VkDevice device, VkPhysicalDevice physical, const ImageInfo& info);
    ~Image();
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    const std::vector<VkImageView>& subresourceViews() const { return subresourceViews_; }
    VkImageView arrayView() const { return arrayView_; }  ///< ImageInfo::arrayView
    const ImageInfo& info() const { return info_; }
    /// What volshadow binds: the image and its views.
    volshadow::ImageBinding binding() const { return {image_, view_, subresourceViews_}; }

private:
    VkDevice device_;
    ImageInfo info_;
    VkImage image_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    VkImageView arrayView_ = VK_NULL_HANDLE;
    std::vector<VkImageView> subresourceViews_;
};

/// The aspects of `format` a barrier or view names (depth and stencil both for a packed one).
VkImageAspectFlags aspectsOf(VkFormat format);

}  // namespace host
