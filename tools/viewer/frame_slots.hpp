#pragma once
// The frames in flight: per slot a command buffer, the fence of its last submission and the
// semaphore its swapchain image is acquired with. A slot is reused once its fence signals.

#include <cstdint>
#include <optional>
#include <vector>

#include <vulkan/vulkan_core.h>

namespace vs::vk {
class Context;
}

namespace vs::viewer {

inline constexpr uint32_t kFramesInFlight = 2;

class FrameSlots {
public:
    FrameSlots(vk::Context& context, uint32_t count);
    ~FrameSlots();
    FrameSlots(const FrameSlots&) = delete;
    FrameSlots& operator=(const FrameSlots&) = delete;

    uint32_t count() const { return uint32_t(slots_.size()); }
    /// Waits until slot `slot`'s last frame has completed; returns whether it had one.
    bool wait(uint32_t slot);
    /// Starts recording slot `slot`'s command buffer (after wait()).
    VkCommandBuffer begin(uint32_t slot);
    VkSemaphore acquired(uint32_t slot) const { return slots_.at(slot).acquired; }
    /// Ends and submits the slot's commands: waits for `waitFor` (an acquired image) at the
    /// colour-attachment stage, signals `signal` when done (either may be null).
    void submit(uint32_t slot, VkSemaphore waitFor, VkSemaphore signal);

private:
    struct Slot {
        VkCommandPool pool = VK_NULL_HANDLE;
        VkCommandBuffer commands = VK_NULL_HANDLE;
        VkFence done = VK_NULL_HANDLE;
        VkSemaphore acquired = VK_NULL_HANDLE;
        bool submitted = false;
    };
    vk::Context& context_;
    std::vector<Slot> slots_;
};

}  // namespace vs::viewer
