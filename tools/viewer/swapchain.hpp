#pragma once
// The window's Vulkan swapchain: an 8-bit UNORM format (the display pass writes sRGB codes
// itself, as `volshadow render` PNGs hold them), the present mode asked for (FIFO by default),
// recreation on resize, and a semaphore per image for presenting it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

#include "fg/frame_graph.hpp"

namespace vs::vk {
class Context;
}

namespace vs::viewer {

/// "fifo", "mailbox", "immediate", "fifo-relaxed"; nullopt for another name.
std::optional<VkPresentModeKHR> presentModeNamed(const std::string& name);
const char* presentModeName(VkPresentModeKHR mode);

class Swapchain {
public:
    /// Throws vs::Error when the device cannot present to `surface` or lacks `mode` (naming
    /// --present-mode and the modes it has).
    Swapchain(vk::Context& context, VkSurfaceKHR surface, VkPresentModeKHR mode, VkExtent2D size);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    /// Builds the swapchain anew for `size` (after the GPU finished with the old images).
    void recreate(VkExtent2D size);

    VkFormat format() const { return format_; }
    VkExtent2D extent() const { return extent_; }
    uint32_t imageCount() const { return uint32_t(images_.size()); }
    uint32_t minImageCount() const { return minImages_; }
    fg::PhysicalImage image(uint32_t index) const;
    VkImageView view(uint32_t index) const { return views_.at(index); }
    /// Signalled when image `index` has been rendered; presenting waits on it.
    VkSemaphore renderedSemaphore(uint32_t index) const { return rendered_.at(index); }
    /// Increments whenever the images were made anew (framebuffers of them go stale).
    uint64_t generation() const { return generation_; }

    /// The next image, signalling `acquired` when it is ready; nullopt when the swapchain is
    /// out of date (recreate and try again).
    std::optional<uint32_t> acquire(VkSemaphore acquired);
    /// Presents image `index`; false when the swapchain should be recreated.
    bool present(uint32_t index);

private:
    void create(VkExtent2D size);
    void destroyImages();

    vk::Context& context_;
    VkSurfaceKHR surface_;
    VkPresentModeKHR mode_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkColorSpaceKHR colorSpace_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    VkExtent2D extent_{};
    uint32_t minImages_ = 2;
    uint64_t generation_ = 0;
    std::vector<VkImage> images_;
    std::vector<VkImageView> views_;
    std::vector<VkSemaphore> rendered_;
};

}  // namespace vs::viewer
