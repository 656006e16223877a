#pragma once
// Everything one frame in flight owns: the engine's depth buffer, shadow map and surface
// colour, volshadow's two output images, the read-back of the three, the frame's uniforms,
// command buffer and fence, and the frame graph state of way (a).

#include <vulkan/vulkan_core.h>

#include "conventions.hpp"
#include "gpu_memory.hpp"
#include "host_graph.hpp"

namespace host {

struct FrameSlot {
    FrameSlot(VkDevice device, VkPhysicalDevice physical, VkCommandPool pool, uint32_t width,
              uint32_t height, uint32_t shadowSize, uint32_t shadowLayers);
    ~FrameSlot();
    FrameSlot(const FrameSlot&) = delete;
    FrameSlot& operator=(const FrameSlot&) = delete;

    /// Waits until the GPU is done with the slot's last frame.
    void wait() const;

    VkDevice device;
    Image depth;
    Image shadowMap;
    Image surface;
    Image scatter;
    Image transmittance;
    Buffer lighting;
    Buffer surfacePixels;  ///< read-back, rows top to bottom, kSurfaceFormat
    Buffer scatterPixels;  ///< kVolumetricsFormat
    Buffer transmittancePixels;
    HostGraph graph;
    VkCommandBuffer commands = VK_NULL_HANDLE;
    VkFence done = VK_NULL_HANDLE;  ///< signalled when no frame of the slot is on the GPU
};

}  // namespace host
