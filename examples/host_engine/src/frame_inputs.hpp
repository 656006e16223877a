#pragma once
// What volshadow is told each frame: the engine's camera and depth buffer, its light and
// shadow map, in the engine's own conventions (conventions.hpp), and the scene's medium.

#include <glm/glm.hpp>

#include "conventions.hpp"
#include "scene.hpp"
#include "volshadow/inputs.hpp"

namespace host {

/// The camera of one frame: its view and projection as the pre-pass rasterises them.
struct FrameCamera {
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
};

/// The scene's camera turned by `yaw` radians about the world's +Y through its position.
FrameCamera frameCamera(const Scene& scene, double aspect, double yaw);

volshadow::FrameInputs frameInputs(const Scene& scene, const FrameCamera& camera,
                                   const ShadowViews& shadow, uint32_t width, uint32_t height,
                                   uint32_t shadowSize, const volshadow::Settings& settings);

}  // namespace host
