#pragma once
// The C++ side of shaders/common/frame.glsl: the per-frame constants of every pass.

#include <cstdint>

#include <glm/glm.hpp>

#include "scene/light_projection.hpp"
#include "scene/scene.hpp"
#include "vk/std140_fields.hpp"

#include "../../shaders/common/frame_uniforms.glsl.h"

namespace vs::passes {

/// The block `Frame` of shaders/common/frame.glsl: its fields are defined once, for GLSL and
/// C++, in shaders/common/frame_uniforms.glsl.h (each offset checked against std140).
struct FrameUniforms {
    VS_STD140_FIELDS(VS_FRAME_UNIFORMS)
};

/// The camera's view-projection (Vulkan clip space, depth 0..1, y down) for a w x h image.
glm::dmat4 cameraViewProjection(const scene::Camera& camera, double aspect);

FrameUniforms makeFrameUniforms(const scene::Scene& scene, const scene::LightProjection& light,
                                uint32_t width, uint32_t height, uint32_t shadowSize,
                                uint32_t marchSteps);

}  // namespace vs::passes
