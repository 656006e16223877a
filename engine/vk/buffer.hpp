#pragma once
// A host-visible, persistently mapped buffer: staging for uploads and readbacks, and uniform
// data. lavapipe has one memory type; on a discrete GPU these live in host memory, which is
// what staging wants.

#include <cstddef>

#include <vulkan/vulkan_core.h>

namespace vs::vk {

class Context;

class Buffer {
public:
    Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage);
    ~Buffer();
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    std::byte* mapped() const { return mapped_; }

private:
    VkDevice device_;
    const VkAllocationCallbacks* allocator_;  ///< the context's (a host's callbacks)
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_;
    std::byte* mapped_ = nullptr;
};

}  // namespace vs::vk
