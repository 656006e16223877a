#pragma once
// Composite (fragment form): final = surface * exp(-sigma_t d) + in-scattering, plus the
// transmittance AOV. Without a medium it passes the surface through.

#include "fg/frame_graph.hpp"
#include "passes/pass_resources.hpp"

namespace vs::passes {

struct CompositeOutputs {
    fg::ImageHandle finalRadiance;  ///< RGBA32F
    fg::ImageHandle transmittance;  ///< RGBA32F
};

struct CompositeTargets {
    fg::ImageHandle finalRadiance;
    fg::ImageHandle transmittance;
};

/// `scatter` is invalid for a scene without a medium, and for a medium that scatters nothing
/// (sigma_s = 0): then only its transmittance applies.
CompositeOutputs addCompositePass(fg::FrameGraph& graph, const PassResources& resources,
                                  uint32_t width, uint32_t height, fg::ImageHandle surface,
                                  fg::ImageHandle surfaceDistance, fg::ImageHandle scatter,
                                  const CompositeTargets& targets = {});

}  // namespace vs::passes
