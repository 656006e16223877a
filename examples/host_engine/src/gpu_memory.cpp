#include "gpu_memory.hpp"

#include "check.hpp"

namespace host {

namespace {

uint32_t memoryType(VkPhysicalDevice physical, uint32_t typeBits, VkMemoryPropertyFlags wanted) {
    VkPhysicalDeviceMemoryProperties memory{};
    vkGetPhysicalDeviceMemoryProperties(physical, &memory);
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
        if ((typeBits & (1u << i)) != 0 &&
            (memory.memoryTypes[i].propertyFlags & wanted) == wanted) {
            return i;
        }
    }
    fail("no memory type with properties " + std::to_string(wanted));
}

VkDeviceMemory allocate(VkDevice device, VkPhysicalDevice physical,
                        const VkMemoryRequirements& needs, VkMemoryPropertyFlags wanted) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = needs.size;
    info.memoryTypeIndex = memoryType(physical, needs.memoryTypeBits, wanted);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    HOST_VK(vkAllocateMemory(device, &info, nullptr, &memory));
    return memory;
}

}  // namespace

VkImageAspectFlags aspectsOf(VkFormat format) {
    switch (format) {
        case VK_FORMAT_D16_UNORM:
        case VK_FORMAT_X8_D24_UNORM_PACK32:
        case VK_FORMAT_D32_SFLOAT:
            return VK_IMAGE_ASPECT_DEPTH_BIT;
        case VK_FORMAT_D16_UNORM_S8_UINT:
        case VK_FORMAT_D24_UNORM_S8_UINT:
        case VK_FORMAT_D32_SFLOAT_S8_UINT:
            return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
        default:
            return VK_IMAGE_ASPECT_COLOR_BIT;
    }
}

Buffer::Buffer(VkDevice device, VkPhysicalDevice physical, VkDeviceSize bytes,
               VkBufferUsageFlags usage)
    : device_(device), bytes_(bytes) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = bytes;
    info.usage = usage;
    HOST_VK(vkCreateBuffer(device, &info, nullptr, &buffer_));
    VkMemoryRequirements needs{};
    vkGetBufferMemoryRequirements(device, buffer_, &needs);
    memory_ = allocate(device, physical, needs,
                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    HOST_VK(vkBindBufferMemory(device, buffer_, memory_, 0));
    HOST_VK(vkMapMemory(device, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
}

Buffer::~Buffer() {
    vkDestroyBuffer(device_, buffer_, nullptr);
    vkFreeMemory(device_, memory_, nullptr);
}

Image::Image(VkDevice device, VkPhysicalDevice physical, const ImageInfo& info)
    : device_(device), info_(info) {
    VkImageCreateInfo create{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    create.flags = info.cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
    create.imageType = VK_IMAGE_TYPE_2D;
    create.format = info.format;
    create.extent = {info.width, info.height, 1};
    create.mipLevels = info.mipLevels;
    create.arrayLayers = info.layers;
    create.samples = VK_SAMPLE_COUNT_1_BIT;
    create.tiling = VK_IMAGE_TILING_OPTIMAL;
    create.usage = info.usage;
    HOST_VK(vkCreateImage(device, &create, nullptr, &image_));
    VkMemoryRequirements needs{};
    vkGetImageMemoryRequirements(device, image_, &needs);
    memory_ = allocate(device, physical, needs, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    HOST_VK(vkBindImageMemory(device, image_, memory_, 0));

    // Views read one aspect: a sampled depth/stencil view must name depth alone.
    const VkImageAspectFlags aspect = aspectsOf(info.format) & ~VK_IMAGE_ASPECT_STENCIL_BIT;
    const auto makeView = [&](VkImageViewType type, uint32_t level, uint32_t levels, uint32_t layer,
                              uint32_t layers) {
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = image_;
        view.viewType = type;
        view.format = info.format;
        view.subresourceRange = {aspect, level, levels, layer, layers};
        VkImageView made = VK_NULL_HANDLE;
        HOST_VK(vkCreateImageView(device, &view, nullptr, &made));
        return made;
    };
    const VkImageViewType whole = info.cube         ? VK_IMAGE_VIEW_TYPE_CUBE
                                  : info.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY
                                                    : VK_IMAGE_VIEW_TYPE_2D;
    view_ = makeView(whole, 0, info.mipLevels, 0, info.layers);
    if (info.arrayView) {
        arrayView_ = makeView(VK_IMAGE_VIEW_TYPE_2D_ARRAY, 0, info.mipLevels, 0, info.layers);
    }
    if (info.layers * info.mipLevels > 1) {
        for (uint32_t level = 0; level < info.mipLevels; ++level) {
            for (uint32_t layer = 0; layer < info.layers; ++layer) {
                subresourceViews_.push_back(makeView(VK_IMAGE_VIEW_TYPE_2D, level, 1, layer, 1));
            }
        }
    }
}

Image::~Image() {
    for (VkImageView view : subresourceViews_) {
        vkDestroyImageView(device_, view, nullptr);
    }
    vkDestroyImageView(device_, arrayView_, nullptr);
    vkDestroyImageView(device_, view_, nullptr);
    vkDestroyImage(device_, image_, nullptr);
    vkFreeMemory(device_, memory_, nullptr);
}

}  // namespace host
