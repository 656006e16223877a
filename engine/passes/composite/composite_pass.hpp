#pragma once
// Composite (fragment form): final = surface * exp(-sigma_t d) + in-scattering, or the
// transmittance AOV exp(-sigma_t d). It writes the one its frame reads. Without a medium the
// final radiance is the surface.

#include "fg/frame_graph.hpp"
#include "passes/pass_resources.hpp"

namespace vs::passes {

/// The image the composite writes.
enum class CompositeOutput {
    FinalRadiance,  ///< reads the surface, its distance and the scattering
    Transmittance,  ///< reads the surface distance alone; needs a medium
};

/// `scatter` is invalid for a scene without a medium, and for a medium that scatters nothing
/// (sigma_s = 0): then only its transmittance applies. The output is `target` where valid, else
/// a new RGBA32F image. Returns the image written. Throws vs::Error for the transmittance of a
/// scene without a medium (it is 1: nothing to compute).
fg::ImageHandle addCompositePass(fg::FrameGraph& graph, const PassResources& resources,
                                 uint32_t width, uint32_t height, fg::ImageHandle surface,
                                 fg::ImageHandle surfaceDistance, fg::ImageHandle scatter,
                                 CompositeOutput output, fg::ImageHandle target = {});

}  // namespace vs::passes
