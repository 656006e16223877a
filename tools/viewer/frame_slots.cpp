#include "viewer/frame_slots.hpp"

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace vs::viewer {

FrameSlots::FrameSlots(vk::Context& context, uint32_t count) : context_(context) {
    const VkDevice device = context.device();
    for (uint32_t i = 0; i < count; ++i) {
        Slot s;
        VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pool.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        pool.queueFamilyIndex = context.queueFamily();
        VK_CHECK(vkCreateCommandPool(device, &pool, context.allocator(), &s.pool));
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = s.pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &s.commands));
        VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VK_CHECK(vkCreateFence(device, &fence, context.allocator(), &s.done));
        VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VK_CHECK(vkCreateSemaphore(device, &semaphore, context.allocator(), &s.acquired));
        slots_.push_back(s);
    }
}

FrameSlots::~FrameSlots() {
    const VkDevice device = context_.device();
    vkDeviceWaitIdle(device);
    for (Slot& s : slots_) {
        vkDestroySemaphore(device, s.acquired, context_.allocator());
        vkDestroyFence(device, s.done, context_.allocator());
        vkDestroyCommandPool(device, s.pool, context_.allocator());
    }
}

bool FrameSlots::wait(uint32_t slot) {
    Slot& s = slots_.at(slot);
    if (!s.submitted) {
        return false;
    }
    VK_CHECK(vkWaitForFences(context_.device(), 1, &s.done, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(context_.device(), 1, &s.done));
    s.submitted = false;
    return true;
}

VkCommandBuffer FrameSlots::begin(uint32_t slot) {
    Slot& s = slots_.at(slot);
    VK_CHECK(vkResetCommandPool(context_.device(), s.pool, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(s.commands, &begin));
    return s.commands;
}

void FrameSlots::submit(uint32_t slot, VkSemaphore waitFor, VkSemaphore signal) {
    Slot& s = slots_.at(slot);
    VK_CHECK(vkEndCommandBuffer(s.commands));
    VkCommandBufferSubmitInfo commands{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    commands.commandBuffer = s.commands;
    VkSemaphoreSubmitInfo waitInfo{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    waitInfo.semaphore = waitFor;
    waitInfo.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSemaphoreSubmitInfo signalInfo{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signalInfo.semaphore = signal;
    signalInfo.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = waitFor != VK_NULL_HANDLE ? 1 : 0;
    submit.pWaitSemaphoreInfos = &waitInfo;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &commands;
    submit.signalSemaphoreInfoCount = signal != VK_NULL_HANDLE ? 1 : 0;
    submit.pSignalSemaphoreInfos = &signalInfo;
    VK_CHECK(vkQueueSubmit2(context_.queue(), 1, &submit, s.done));
    s.submitted = true;
}

}  // namespace vs::viewer
