#pragma once
// The C++ side of shaders/common/frame.glsl: the per-frame constants of every pass.

#include <cstdint>

#include <glm/glm.hpp>

#include "scene/light_projection.hpp"
#include "scene/scene.hpp"

namespace vs::passes {

// std140 with vec4s only, so the C++ layout is the GLSL layout.
struct FrameUniforms {
    glm::mat4 cameraViewProjection;
    glm::vec4 cameraPosition;
    glm::vec4 cameraForward;
    glm::vec4 cameraRight;
    glm::vec4 cameraUp;
    glm::vec4 imageSize;
    glm::vec4 lightPosition;
    glm::vec4 lightForward;
    glm::vec4 lightRight;
    glm::vec4 lightUp;
    glm::vec4 lightIntensity;
    glm::vec4 shadowParams;
    glm::vec4 shadowOrigin;
    glm::vec4 sigmaS;
    glm::vec4 sigmaT;
};
static_assert(sizeof(FrameUniforms) == 64 + 14 * 16, "must match shaders/common/frame.glsl");

/// The camera's view-projection (Vulkan clip space, depth 0..1, y down) for a w x h image.
glm::dmat4 cameraViewProjection(const scene::Camera& camera, double aspect);

FrameUniforms makeFrameUniforms(const scene::Scene& scene, const scene::LightProjection& light,
                                uint32_t width, uint32_t height, uint32_t shadowSize,
                                uint32_t marchSteps);

}  // namespace vs::passes
