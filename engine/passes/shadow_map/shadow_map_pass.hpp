#pragma once
// Light shadow map (fragment form): the scene rasterised from the light into R32F distance
// texels (layout in engine/scene/light_projection.hpp). Spot and directional lights get one
// 2D map; a point light gets a cube map, one pass per face.

#include "fg/frame_graph.hpp"
#include "passes/pass_resources.hpp"
#include "scene/light_projection.hpp"

namespace vs::passes {

/// The shadow map's description for a light projection and a side length.
fg::ImageDesc shadowMapDesc(const scene::LightProjection& projection, uint32_t size);

/// Adds the shadow-map pass(es). Writes into `target` (an image with shadowMapDesc) or a new
/// transient one; returns the final version, ready to be sampled.
fg::ImageHandle addShadowMapPasses(fg::FrameGraph& graph, const PassResources& resources,
                                   const scene::LightProjection& projection, uint32_t size,
                                   fg::ImageHandle target = {});

/// The shadow-map passes' geometry from the light, depth alone (no fragment output), one pass
/// per face ("depth-only light"), kept though nothing reads them: what the shadow-map pass is
/// measured against (RenderSettings::depthOnlyPasses, docs/results.md).
void addDepthOnlyLightPasses(fg::FrameGraph& graph, const PassResources& resources,
                             const scene::LightProjection& projection, uint32_t size);

}  // namespace vs::passes
