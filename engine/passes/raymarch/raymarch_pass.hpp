#pragma once
// Brute-force ray marching of the in-scattering integral (the slides' "naive approach"):
// N equal steps per camera ray, one shadow-map lookup each. Fragment form (DX9 profile) and
// compute form compute the same function (shaders/raymarch/raymarch.glsl); they differ only
// in how the result is written (render target or storage image).

#include "fg/frame_graph.hpp"
#include "passes/pass_resources.hpp"

namespace vs::passes {

/// Returns the in-scattered radiance L(v) per pixel (RGBA32F; alpha unused).
fg::ImageHandle addRaymarchPass(fg::FrameGraph& graph, const PassResources& resources,
                                uint32_t width, uint32_t height, fg::PassForm form,
                                fg::ImageHandle surfaceDistance, fg::ImageHandle shadowMap,
                                fg::ImageHandle target = {});

}  // namespace vs::passes
