#pragma once
// The viewer's GLFW window: opening it (or saying clearly why there is no display), its
// framebuffer size, minimise, a script's resize, and the input the camera needs.

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

struct GLFWwindow;

namespace vs::viewer {

class Window {
public:
    /// Opens a window of `width` x `height` pixels (no client API: Vulkan draws it). Throws
    /// vs::Error when there is no display to open it on, naming what GLFW said.
    Window(uint32_t width, uint32_t height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    /// The instance extensions a surface on this window needs.
    std::vector<const char*> instanceExtensions() const;
    /// The surface to present to (the caller destroys it before the instance).
    VkSurfaceKHR createSurface(VkInstance instance) const;

    GLFWwindow* handle() const { return window_; }
    bool shouldClose() const;
    void requestClose();
    void pollEvents();
    /// The framebuffer's size in pixels; 0 x 0 while minimised.
    VkExtent2D framebufferSize() const;
    /// Blocks (handling events) while the window is minimised; false if it was closed meanwhile.
    bool waitWhileMinimised();
    /// Resizes the window and waits until its framebuffer has the size (a script's resize);
    /// throws vs::Error when the window system does not give it within a few seconds.
    void resizeTo(uint32_t width, uint32_t height);
    /// Scroll since the last call (wheel steps).
    double takeScroll();

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace vs::viewer
