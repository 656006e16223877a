#include "vk/buffer.hpp"

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace vs::vk {

Buffer::Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage)
    : device_(context.device()), allocator_(context.allocator()), size_(size) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(device_, &info, allocator_, &buffer_));

    VkMemoryRequirements requirements{};
    vkGetBufferMemoryRequirements(device_, buffer_, &requirements);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = requirements.size;
    alloc.memoryTypeIndex =
        context.memoryType(requirements.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                            VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    try {
        VK_CHECK(vkAllocateMemory(device_, &alloc, allocator_, &memory_));
        VK_CHECK(vkBindBufferMemory(device_, buffer_, memory_, 0));
        void* pointer = nullptr;
        VK_CHECK(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &pointer));
        mapped_ = static_cast<std::byte*>(pointer);
    } catch (...) {
        vkFreeMemory(device_, memory_, allocator_);
        vkDestroyBuffer(device_, buffer_, allocator_);
        throw;
    }
}

Buffer::~Buffer() {
    vkDestroyBuffer(device_, buffer_, allocator_);
    vkFreeMemory(device_, memory_, allocator_);
}

}  // namespace vs::vk
