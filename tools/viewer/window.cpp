#include "viewer/window.hpp"

#include <chrono>
#include <thread>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "core/error.hpp"
#include "vk/check.hpp"

namespace vs::viewer {

namespace {

std::string& lastGlfwError() {
    static std::string message;
    return message;
}

void onGlfwError(int code, const char* description) {
    lastGlfwError() = fmt::format("{} (GLFW error {:#x})", description ? description : "", code);
}

double& scrollSum() {
    static double sum = 0.0;
    return sum;
}

void onScroll(GLFWwindow*, double, double y) {
    scrollSum() += y;
}

// How long a script's resize may take the window system.
constexpr auto kResizeTimeout = std::chrono::seconds(5);

}  // namespace

Window::Window(uint32_t width, uint32_t height, const std::string& title) {
    glfwSetErrorCallback(onGlfwError);
    if (glfwInit() != GLFW_TRUE) {
        fail(
            "view: no display to open a window on: {}. Run it where a display is (DISPLAY "
            "set), under xvfb-run, or render the same frames without a window with "
            "`volshadow render --script FILE --frames-out DIR`",
            lastGlfwError());
    }
    if (glfwVulkanSupported() != GLFW_TRUE) {
        glfwTerminate();
        fail("view: GLFW finds no Vulkan loader that can present to a window: {}", lastGlfwError());
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) {
        const std::string why = lastGlfwError();
        glfwTerminate();
        fail("view: cannot open a {}x{} window: {}", width, height, why);
    }
    // Keys and buttons are polled once a frame (viewer/input.cpp); at lavapipe's few frames
    // a second a tap falls between two polls and was lost. Sticky, a press reads as pressed
    // at the next poll even when the key is already up again.
    glfwSetInputMode(window_, GLFW_STICKY_KEYS, GLFW_TRUE);
    glfwSetInputMode(window_, GLFW_STICKY_MOUSE_BUTTONS, GLFW_TRUE);
    glfwSetScrollCallback(window_, onScroll);
}

Window::~Window() {
    if (window_ != nullptr) {
        glfwDestroyWindow(window_);
    }
    glfwTerminate();
}

std::vector<const char*> Window::instanceExtensions() const {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (names == nullptr) {
        fail("view: GLFW names no Vulkan surface extension: {}", lastGlfwError());
    }
    return {names, names + count};
}

VkSurfaceKHR Window::createSurface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
    return surface;
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(window_) == GLFW_TRUE;
}

void Window::requestClose() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void Window::pollEvents() {
    glfwPollEvents();
}

VkExtent2D Window::framebufferSize() const {
    int w = 0;
    int h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
}

bool Window::waitWhileMinimised() {
    VkExtent2D size = framebufferSize();
    while ((size.width == 0 || size.height == 0) && !shouldClose()) {
        glfwWaitEvents();
        size = framebufferSize();
    }
    return !shouldClose();
}

void Window::resizeTo(uint32_t width, uint32_t height) {
    glfwSetWindowSize(window_, int(width), int(height));
    const auto deadline = std::chrono::steady_clock::now() + kResizeTimeout;
    while (true) {
        glfwPollEvents();
        const VkExtent2D size = framebufferSize();
        if (size.width == width && size.height == height) {
            return;
        }
        if (std::chrono::steady_clock::now() > deadline) {
            fail("view: asked the window system for a {}x{} window; after {} s it is {}x{}", width,
                 height, kResizeTimeout.count(), size.width, size.height);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

double Window::takeScroll() {
    const double s = scrollSum();
    scrollSum() = 0.0;
    return s;
}

}  // namespace vs::viewer
