#pragma once
// A device image with its memory and views, plus upload and readback through staging buffers.

#include <cstddef>
#include <span>
#include <vector>

#include <vulkan/vulkan_core.h>

#include "vk/image_types.hpp"

namespace vs::vk {

class Context;

/// Bytes per texel of the formats volshadow uses; throws for others.
uint32_t texelSize(VkFormat format);
/// Every aspect of the format (depth and stencil for a combined format): what barriers name.
VkImageAspectFlags aspectOf(VkFormat format);
/// The aspect views and copies use: depth alone for a combined depth-stencil format.
VkImageAspectFlags viewAspectOf(VkFormat format);

class Image {
public:
    Image(Context& context, const ImageDesc& desc, VkImageUsageFlags usage);
    ~Image();
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;

    VkImage handle() const { return image_; }
    /// A view of every level and layer (a cube view for cube images).
    VkImageView view() const { return view_; }
    /// A 2D view of one level and layer, for rendering into it; owned by the image.
    VkImageView levelView(uint32_t level, uint32_t layer = 0) const;
    const ImageDesc& desc() const { return desc_; }
    VkImageUsageFlags usage() const { return usage_; }
    PhysicalImage physical() const { return {image_, view_, desc_, levelViews_}; }

private:
    VkImageView makeView(VkImageViewType type, uint32_t level, uint32_t levels, uint32_t layer,
                         uint32_t layers);

    VkDevice device_;
    const VkAllocationCallbacks* allocator_;  ///< the context's (a host's callbacks)
    ImageDesc desc_;
    VkImageUsageFlags usage_;
    VkImage image_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    std::vector<VkImageView> levelViews_;  // index level * layers + layer
};

/// Copies tightly packed texels of level 0, layer 0 into `image`, which must have been
/// created with TRANSFER_DST usage; leaves it in `after` (with the matching barrier).
void uploadImage(Context& context, Image& image, std::span<const std::byte> texels,
                 const Access& after);

/// Reads level `level`, layer `layer` of `image` back, tightly packed. `current` is the state
/// the image is in (its layout and last access); the image returns to that state.
std::vector<std::byte> readbackImage(Context& context, const Image& image, const Access& current,
                                     uint32_t level = 0, uint32_t layer = 0);

/// readbackImage for 32-bit float formats, as floats.
std::vector<float> readbackFloats(Context& context, const Image& image, const Access& current,
                                  uint32_t level = 0, uint32_t layer = 0);

}  // namespace vs::vk
