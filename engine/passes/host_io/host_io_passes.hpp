#pragma once
// The passes between a host engine's images and volshadow's (fragment form):
//   host depth    the host's depth input -> volshadow's surface distance (R32F)
//   host shadow   the host's shadow map -> volshadow's map layout (scene/light_projection.hpp)
//   host output   in-scattering and transmittance into the host's two images
//   host composite colour = colour * transmittance + in-scattering, blended into its target
// See engine/passes/host_io/README.md.

#include <array>
#include <cstdint>

#include <vulkan/vulkan_core.h>

#include "fg/frame_graph.hpp"
#include "passes/host_io/host_params.hpp"
#include "passes/pass_resources.hpp"
#include "scene/light_projection.hpp"

namespace vs::passes {

/// The host's depth image, read as `hostUse` (its layout the host's); returns volshadow's
/// surface distance.
fg::ImageHandle addHostDepthPass(fg::FrameGraph& graph, const PassResources& resources,
                                 uint32_t width, uint32_t height, fg::ImageHandle hostDepth,
                                 const fg::Access& hostUse, const HostDepthParams& params);

/// The host's shadow map resampled into volshadow's layout `projection` at side `size`, into
/// `target` (shadowMapDesc) or a new transient; `uniforms` holds the HostShadowParams. Face f
/// of volshadow's map draws the host layers set in layersOfFace[f] (bit k: layer k; a host
/// map of one layer: bit 0), one draw each (hostLayersOfEachFace says which can supply it).
/// Returns the map, ready to be sampled.
fg::ImageHandle addHostShadowPasses(fg::FrameGraph& graph, const PassResources& resources,
                                    const scene::LightProjection& projection, uint32_t size,
                                    fg::ImageHandle hostShadow, const fg::Access& hostUse,
                                    const std::array<uint32_t, 6>& layersOfFace, VkBuffer uniforms,
                                    fg::ImageHandle target = {});

/// Writes the host's scatter and transmittance images (format `format`), the scatter's alpha
/// as `alpha` says; without `scatter` it clears them to 0 and 1 (no medium), or writes the
/// transmittance and a black scatter (a medium with sigma_s = 0: no scattering pass).
void addHostOutputPass(fg::FrameGraph& graph, const PassResources& resources,
                       fg::ImageHandle scatter, fg::ImageHandle surfaceDistance,
                       fg::ImageHandle scatterTarget, fg::ImageHandle transmittanceTarget,
                       VkFormat format, bool flipRows, ScatterAlpha alpha = ScatterAlpha::One);

/// Blends the medium into the host's colour target (format `format`, holding the surface);
/// without `scatter` (sigma_s = 0) only its transmittance.
void addHostCompositePass(fg::FrameGraph& graph, const PassResources& resources,
                          fg::ImageHandle scatter, fg::ImageHandle surfaceDistance,
                          fg::ImageHandle colorTarget, VkFormat format, bool flipRows);

}  // namespace vs::passes
