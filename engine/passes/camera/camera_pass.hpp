#pragma once
// Camera pass (fragment form): rasterises the scene from the camera; writes diffuse surface
// radiance (lit through the shadow map) and the eye-to-surface distance (0 where the ray
// meets no surface).

#include "fg/frame_graph.hpp"
#include "passes/pass_resources.hpp"

namespace vs::passes {

struct CameraOutputs {
    fg::ImageHandle surfaceRadiance;  ///< RGBA32F
    fg::ImageHandle surfaceDistance;  ///< R32F
};

/// `shadowMap` may be invalid when the scene has no geometry to cast shadows. Valid
/// `targets` are written instead of new transient images.
CameraOutputs addCameraPass(fg::FrameGraph& graph, const PassResources& resources, uint32_t width,
                            uint32_t height, fg::ImageHandle shadowMap,
                            const CameraOutputs& targets = {});

}  // namespace vs::passes
