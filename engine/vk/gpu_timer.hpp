#pragma once
// GPU timestamps around each pass of a frame.

#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

namespace vs::vk {

class Context;

struct PassTime {
    std::string name;
    double ms = 0.0;
};

class GpuTimer {
public:
    GpuTimer(Context& context, uint32_t maxPasses = 128);
    ~GpuTimer();
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;

    /// Starts a frame: resets the queries (recorded into `cmd`).
    void reset(VkCommandBuffer cmd);
    /// `compute`: lavapipe reads near-zero around a lone dispatch unless a barrier follows
    /// the start timestamp (notes/platform.md), so compute passes get one.
    void begin(VkCommandBuffer cmd, const std::string& name, bool compute);
    void end(VkCommandBuffer cmd);
    /// The times of the last frame, after its command buffer has completed.
    std::vector<PassTime> results() const;

private:
    VkDevice device_;
    const VkAllocationCallbacks* allocator_;  ///< the context's (a host's callbacks)
    VkQueryPool pool_ = VK_NULL_HANDLE;
    double periodNs_;
    uint32_t capacity_;
    std::vector<std::string> names_;
};

}  // namespace vs::vk
