#pragma once
// What `volshadow view` and `volshadow render --script` run: the scene, the starting view,
// the script, and where frames and timings go.

#include <cstdint>
#include <optional>
#include <string>

#include <vulkan/vulkan_core.h>

#include "scene/scene.hpp"
#include "viewer/script.hpp"
#include "viewer/view_state.hpp"
#include "vk/context.hpp"

namespace vs::viewer {

struct RunOptions {
    scene::Scene scene;
    ViewState start;  ///< camera, light, medium (or the default fog), settings
    std::optional<Script> script;
    std::string framesOut;      ///< every frame's EXR and PNG go here (empty: none)
    std::string timings;        ///< the timings file (empty: none)
    std::string saveDir = ".";  ///< where F12 writes frames
    uint32_t width = 1024;
    uint32_t height = 768;
    VkPresentModeKHR presentMode = VK_PRESENT_MODE_FIFO_KHR;
    vk::ContextOptions context;
};

/// `volshadow view`: the window, until it is closed or the script ends. Returns the exit code.
int runWindowed(const RunOptions& options);
/// `volshadow render --script`: the same frames into offscreen images.
int runHeadless(const RunOptions& options);

}  // namespace vs::viewer
