#include "viewer/swapchain.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

namespace vs::viewer {

namespace {

struct NamedMode {
    const char* name;
    VkPresentModeKHR mode;
};
constexpr NamedMode kModes[] = {{"fifo", VK_PRESENT_MODE_FIFO_KHR},
                                {"mailbox", VK_PRESENT_MODE_MAILBOX_KHR},
                                {"immediate", VK_PRESENT_MODE_IMMEDIATE_KHR},
                                {"fifo-relaxed", VK_PRESENT_MODE_FIFO_RELAXED_KHR}};

// The picture is written as sRGB codes (shaders/viewer/display.frag.glsl): a UNORM image shows
// them as they are; an SRGB image would encode them twice.
constexpr VkFormat kFormats[] = {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM};

}  // namespace

std::optional<VkPresentModeKHR> presentModeNamed(const std::string& name) {
    for (const NamedMode& m : kModes) {
        if (name == m.name) {
            return m.mode;
        }
    }
    return std::nullopt;
}

const char* presentModeName(VkPresentModeKHR mode) {
    for (const NamedMode& m : kModes) {
        if (mode == m.mode) {
            return m.name;
        }
    }
    return "other";
}

Swapchain::Swapchain(vk::Context& context, VkSurfaceKHR surface, VkPresentModeKHR mode,
                     VkExtent2D size)
    : context_(context), surface_(surface), mode_(mode) {
    VkBool32 supported = VK_FALSE;
    VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(context.physicalDevice(), context.queueFamily(),
                                                  surface, &supported));
    if (supported != VK_TRUE) {
        fail("view: device '{}' cannot present to this window from its queue",
             context.properties().deviceName);
    }
    uint32_t count = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physicalDevice(), surface, &count,
                                                       nullptr));
    std::vector<VkPresentModeKHR> modes(count);
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physicalDevice(), surface, &count,
                                                       modes.data()));
    if (std::find(modes.begin(), modes.end(), mode) == modes.end()) {
        std::string names;
        for (VkPresentModeKHR m : modes) {
            names += fmt::format("{}{}", names.empty() ? "" : ", ", presentModeName(m));
        }
        fail("--present-mode {}: this window's device has {}", presentModeName(mode), names);
    }
    VK_CHECK(
        vkGetPhysicalDeviceSurfaceFormatsKHR(context.physicalDevice(), surface, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physicalDevice(), surface, &count,
                                                  formats.data()));
    for (VkFormat wanted : kFormats) {
        for (const VkSurfaceFormatKHR& f : formats) {
            if (format_ == VK_FORMAT_UNDEFINED && f.format == wanted &&
                f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
                format_ = f.format;
                colorSpace_ = f.colorSpace;
            }
        }
    }
    if (format_ == VK_FORMAT_UNDEFINED) {
        fail("view: the window offers no B8G8R8A8_UNORM or R8G8B8A8_UNORM swapchain format");
    }
    create(size);
}

Swapchain::~Swapchain() {
    vkDeviceWaitIdle(context_.device());
    destroyImages();
    if (swapchain_ != VK_NULL_HANDLE) {
        vkDestroySwapchainKHR(context_.device(), swapchain_, context_.allocator());
    }
}

void Swapchain::destroyImages() {
    for (VkImageView v : views_) {
        vkDestroyImageView(context_.device(), v, context_.allocator());
    }
    for (VkSemaphore s : rendered_) {
        vkDestroySemaphore(context_.device(), s, context_.allocator());
    }
    views_.clear();
    rendered_.clear();
    images_.clear();
}

void Swapchain::create(VkExtent2D size) {
    VkSurfaceCapabilitiesKHR caps{};
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physicalDevice(), surface_, &caps));
    const VkImageUsageFlags usage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if ((caps.supportedUsageFlags & usage) != usage) {
        fail("view: the window's swapchain images cannot be rendered to and copied from");
    }
    extent_ = caps.currentExtent.width != UINT32_MAX ? caps.currentExtent : size;
    extent_.width = std::clamp(extent_.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent_.height =
        std::clamp(extent_.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    // One image more than the minimum, so that acquiring does not wait for the presentation
    // engine while two frames are in flight.
    minImages_ = std::max(caps.minImageCount + 1, 2u);
    if (caps.maxImageCount != 0) {
        minImages_ = std::min(minImages_, caps.maxImageCount);
    }
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = minImages_;
    info.imageFormat = format_;
    info.imageColorSpace = colorSpace_;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = usage;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = mode_;
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_;
    VkSwapchainKHR made = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSwapchainKHR(context_.device(), &info, context_.allocator(), &made));
    if (swapchain_ != VK_NULL_HANDLE) {
        vkDestroySwapchainKHR(context_.device(), swapchain_, context_.allocator());
    }
    swapchain_ = made;

    uint32_t count = 0;
    VK_CHECK(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, nullptr));
    images_.resize(count);
    VK_CHECK(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, images_.data()));
    for (VkImage image : images_) {
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = image;
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = format_;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView made_view = VK_NULL_HANDLE;
        VK_CHECK(vkCreateImageView(context_.device(), &view, context_.allocator(), &made_view));
        views_.push_back(made_view);
        VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore rendered = VK_NULL_HANDLE;
        VK_CHECK(vkCreateSemaphore(context_.device(), &semaphore, context_.allocator(), &rendered));
        rendered_.push_back(rendered);
    }
    ++generation_;
}

void Swapchain::recreate(VkExtent2D size) {
    vkDeviceWaitIdle(context_.device());
    destroyImages();
    create(size);
}

fg::PhysicalImage Swapchain::image(uint32_t index) const {
    return {images_.at(index),
            views_.at(index),
            {.width = extent_.width, .height = extent_.height, .format = format_},
            {}};
}

std::optional<uint32_t> Swapchain::acquire(VkSemaphore acquired) {
    uint32_t index = 0;
    const VkResult result = vkAcquireNextImageKHR(context_.device(), swapchain_, UINT64_MAX,
                                                  acquired, VK_NULL_HANDLE, &index);
    if (result == VK_ERROR_OUT_OF_DATE_KHR) {
        return std::nullopt;
    }
    if (result != VK_SUBOPTIMAL_KHR) {
        VK_CHECK(result);
    }
    return index;
}

bool Swapchain::present(uint32_t index) {
    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &rendered_.at(index);
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain_;
    info.pImageIndices = &index;
    const VkResult result = vkQueuePresentKHR(context_.queue(), &info);
    if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) {
        return false;
    }
    VK_CHECK(result);
    return true;
}

}  // namespace vs::viewer
