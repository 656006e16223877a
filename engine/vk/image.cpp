#include "vk/image.hpp"

#include <cstring>

#include "core/error.hpp"
#include "vk/buffer.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

namespace vs::vk {

uint32_t texelSize(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R8G8B8A8_UNORM:
        case VK_FORMAT_R8G8B8A8_SRGB:
        case VK_FORMAT_R32_SFLOAT:
        case VK_FORMAT_R16G16_SFLOAT:
        case VK_FORMAT_D32_SFLOAT:
        case VK_FORMAT_X8_D24_UNORM_PACK32:
        case VK_FORMAT_R32_UINT:
        case VK_FORMAT_R8G8B8A8_UINT:
            return 4;
        case VK_FORMAT_R16_SFLOAT:
        case VK_FORMAT_D16_UNORM:
            return 2;
        case VK_FORMAT_R32G32_SFLOAT:
        case VK_FORMAT_R16G16B16A16_SFLOAT:
            return 8;
        case VK_FORMAT_R32G32B32A32_SFLOAT:
            return 16;
        default:
            fail("texelSize: format {} is not one volshadow uses", static_cast<int>(format));
    }
}

VkImageAspectFlags aspectOf(VkFormat format) {
    switch (format) {
        case VK_FORMAT_D16_UNORM:
        case VK_FORMAT_D32_SFLOAT:
        case VK_FORMAT_X8_D24_UNORM_PACK32:
            return VK_IMAGE_ASPECT_DEPTH_BIT;
        case VK_FORMAT_D16_UNORM_S8_UINT:
        case VK_FORMAT_D24_UNORM_S8_UINT:
        case VK_FORMAT_D32_SFLOAT_S8_UINT:
            return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
        default:
            return VK_IMAGE_ASPECT_COLOR_BIT;
    }
}

VkImageAspectFlags viewAspectOf(VkFormat format) {
    const VkImageAspectFlags aspects = aspectOf(format);
    return (aspects & VK_IMAGE_ASPECT_DEPTH_BIT) != 0
               ? VkImageAspectFlags{VK_IMAGE_ASPECT_DEPTH_BIT}
               : aspects;
}

Image::Image(Context& context, const ImageDesc& desc, VkImageUsageFlags usage)
    : device_(context.device()), allocator_(context.allocator()), desc_(desc), usage_(usage) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.flags = desc.cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.width, desc.height, 1};
    info.mipLevels = desc.mipLevels;
    info.arrayLayers = desc.layers;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VK_CHECK(vkCreateImage(device_, &info, allocator_, &image_));

    try {
        VkMemoryRequirements requirements{};
        vkGetImageMemoryRequirements(device_, image_, &requirements);
        VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        alloc.allocationSize = requirements.size;
        alloc.memoryTypeIndex =
            context.memoryType(requirements.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        VK_CHECK(vkAllocateMemory(device_, &alloc, allocator_, &memory_));
        VK_CHECK(vkBindImageMemory(device_, image_, memory_, 0));
        const VkImageViewType type = desc.cube         ? VK_IMAGE_VIEW_TYPE_CUBE
                                     : desc.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY
                                                       : VK_IMAGE_VIEW_TYPE_2D;
        view_ = makeView(type, 0, desc.mipLevels, 0, desc.layers);
        // Single-subresource views exist from the start so that PhysicalImage can hand them
        // to passes that render into a mip level or a cube face.
        if (desc.mipLevels * desc.layers > 1) {
            for (uint32_t level = 0; level < desc.mipLevels; ++level) {
                for (uint32_t layer = 0; layer < desc.layers; ++layer) {
                    levelViews_.push_back(makeView(VK_IMAGE_VIEW_TYPE_2D, level, 1, layer, 1));
                }
            }
        }
    } catch (...) {
        for (VkImageView view : levelViews_) {
            vkDestroyImageView(device_, view, allocator_);
        }
        vkDestroyImageView(device_, view_, allocator_);
        vkDestroyImage(device_, image_, allocator_);
        vkFreeMemory(device_, memory_, allocator_);
        throw;
    }
}

Image::~Image() {
    for (VkImageView view : levelViews_) {
        vkDestroyImageView(device_, view, allocator_);
    }
    vkDestroyImageView(device_, view_, allocator_);
    vkDestroyImage(device_, image_, allocator_);
    vkFreeMemory(device_, memory_, allocator_);
}

VkImageView Image::makeView(VkImageViewType type, uint32_t level, uint32_t levels, uint32_t layer,
                            uint32_t layers) {
    VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    info.image = image_;
    info.viewType = type;
    info.format = desc_.format;
    info.subresourceRange = {viewAspectOf(desc_.format), level, levels, layer, layers};
    VkImageView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(device_, &info, allocator_, &view));
    return view;
}

VkImageView Image::levelView(uint32_t level, uint32_t layer) const {
    if (level >= desc_.mipLevels || layer >= desc_.layers) {
        fail("Image::levelView: level {} layer {} outside a {}-level {}-layer image", level, layer,
             desc_.mipLevels, desc_.layers);
    }
    return levelViews_.empty() ? view_
                               : levelViews_[static_cast<size_t>(level) * desc_.layers + layer];
}

namespace {

VkImageMemoryBarrier2 barrierFor(const Image& image, const Access& src, const Access& dst) {
    VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    barrier.srcStageMask = src.stage;
    barrier.srcAccessMask = src.access;
    barrier.dstStageMask = dst.stage;
    barrier.dstAccessMask = dst.access;
    barrier.oldLayout = src.layout;
    barrier.newLayout = dst.layout;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image.handle();
    barrier.subresourceRange = {aspectOf(image.desc().format), 0, VK_REMAINING_MIP_LEVELS, 0,
                                VK_REMAINING_ARRAY_LAYERS};
    return barrier;
}

void pipelineBarrier(VkCommandBuffer cmd, const VkImageMemoryBarrier2& barrier) {
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dependency);
}

VkDeviceSize levelBytes(const ImageDesc& desc, uint32_t level) {
    const uint32_t w = std::max(1u, desc.width >> level);
    const uint32_t h = std::max(1u, desc.height >> level);
    return static_cast<VkDeviceSize>(w) * h * texelSize(desc.format);
}

}  // namespace

void uploadImage(Context& context, Image& image, std::span<const std::byte> texels,
                 const Access& after) {
    const ImageDesc& desc = image.desc();
    const VkDeviceSize bytes = levelBytes(desc, 0);
    if (texels.size() != bytes) {
        fail("uploadImage: {} bytes given for a {}x{} image of {} bytes per texel ({} bytes)",
             texels.size(), desc.width, desc.height, texelSize(desc.format), bytes);
    }
    Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    std::memcpy(staging.mapped(), texels.data(), texels.size());
    context.submitAndWait([&](VkCommandBuffer cmd) {
        pipelineBarrier(cmd, barrierFor(image, access::kNone, access::kTransferDst));
        VkBufferImageCopy region{};
        region.imageSubresource = {viewAspectOf(desc.format), 0, 0, 1};
        region.imageExtent = {desc.width, desc.height, 1};
        vkCmdCopyBufferToImage(cmd, staging.handle(), image.handle(),
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        pipelineBarrier(cmd, barrierFor(image, access::kTransferDst, after));
    });
}

std::vector<std::byte> readbackImage(Context& context, const Image& image, const Access& current,
                                     uint32_t level, uint32_t layer) {
    const ImageDesc& desc = image.desc();
    const VkDeviceSize bytes = levelBytes(desc, level);
    Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    context.submitAndWait([&](VkCommandBuffer cmd) {
        pipelineBarrier(cmd, barrierFor(image, current, access::kTransferSrc));
        VkBufferImageCopy region{};
        region.imageSubresource = {viewAspectOf(desc.format), level, layer, 1};
        region.imageExtent = {std::max(1u, desc.width >> level), std::max(1u, desc.height >> level),
                              1};
        vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               staging.handle(), 1, &region);
        // Back to where the caller had it, so the next frame's plan still holds.
        Access restore = current;
        if (restore.layout == VK_IMAGE_LAYOUT_UNDEFINED) {
            restore = access::kTransferSrc;
        }
        pipelineBarrier(cmd, barrierFor(image, access::kTransferSrc, restore));
    });
    std::vector<std::byte> out(bytes);
    std::memcpy(out.data(), staging.mapped(), bytes);
    return out;
}

std::vector<float> readbackFloats(Context& context, const Image& image, const Access& current,
                                  uint32_t level, uint32_t layer) {
    const VkFormat format = image.desc().format;
    if (format != VK_FORMAT_R32_SFLOAT && format != VK_FORMAT_R32G32_SFLOAT &&
        format != VK_FORMAT_R32G32B32A32_SFLOAT && format != VK_FORMAT_D32_SFLOAT) {
        fail("readbackFloats: format {} is not a 32-bit float format", static_cast<int>(format));
    }
    const std::vector<std::byte> bytes = readbackImage(context, image, current, level, layer);
    std::vector<float> out(bytes.size() / sizeof(float));
    std::memcpy(out.data(), bytes.data(), bytes.size());
    return out;
}

}  // namespace vs::vk
