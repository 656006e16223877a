#pragma once
// Camera pass (fragment form): rasterises the scene from the camera; writes diffuse surface
// radiance (lit through the shadow map) and the eye-to-surface distance (0 where the ray
// meets no surface). It draws the scene one material at a time (GeometrySettings::batching),
// after a depth-only pre-pass where GeometrySettings::depthPrepass asks for one.

#include <string>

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

/// A depth-only pass of the camera pass's geometry (D32, cleared to 1), named `name`: the
/// camera pass's pre-pass ("camera depth"), or, with `keep` (kept though nothing reads it),
/// the bare depth-only pass the camera pass is measured against.
fg::ImageHandle addCameraDepthPass(fg::FrameGraph& graph, const PassResources& resources,
                                   const std::string& name, uint32_t width, uint32_t height,
                                   bool keep);

}  // namespace vs::passes
