#pragma once
// Dear ImGui on the window (Debian's libimgui-dev: its GLFW backend for input, its Vulkan
// backend for drawing). That Vulkan backend draws inside a render pass object: the overlay
// keeps one that loads and stores the picture in COLOR_ATTACHMENT_OPTIMAL, and a framebuffer
// per swapchain image.

#include <cstdint>
#include <map>

#include <vulkan/vulkan_core.h>

#include "fg/frame_graph.hpp"

namespace vs::vk {
class Context;
}

namespace vs::viewer {

class Swapchain;
class Window;

class Overlay {
public:
    Overlay(vk::Context& context, Window& window, const Swapchain& swapchain,
            uint32_t framesInFlight);
    ~Overlay();
    Overlay(const Overlay&) = delete;
    Overlay& operator=(const Overlay&) = delete;

    /// Starts the UI of a frame (before the panel's ImGui calls).
    void begin();
    /// Ends it: the draw data that draw() records.
    void end();
    /// Records the overlay into `target`, a swapchain image in COLOR_ATTACHMENT_OPTIMAL.
    void draw(VkCommandBuffer cmd, const fg::PhysicalImage& target);
    /// After the swapchain was made anew: drops the framebuffers of the old images.
    void swapchainChanged(const Swapchain& swapchain);

    bool wantsMouse() const;
    bool wantsKeyboard() const;

private:
    VkFramebuffer framebufferFor(const fg::PhysicalImage& target);

    vk::Context& context_;
    VkDescriptorPool descriptors_ = VK_NULL_HANDLE;
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    std::map<VkImageView, VkFramebuffer> framebuffers_;
};

}  // namespace vs::viewer
