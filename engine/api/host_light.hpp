#pragma once
// A host's light and shadow map in volshadow's terms: the scene::Light, the shadow-map layout
// volshadow resamples the host's map into (for spot and directional lights derived from the
// host's matrices, so that the two agree texel for texel), and the resampling constants.

#include "passes/host_io/host_params.hpp"
#include "scene/light_projection.hpp"
#include "scene/scene.hpp"
#include "volshadow/inputs.hpp"

namespace vs::api {

struct HostLight {
    scene::Light light;
    scene::LightProjection projection;
    passes::HostShadowParams shadow{};
    uint32_t shadowSize = 16;  ///< side of volshadow's map (the host's)
    bool shadowed = false;
    bool layered = false;  ///< the host's map has six layers (a point light)
};

/// Throws vs::Error naming the field ("light.outerConeAngle", "shadowMap.viewProjection[0]").
/// `cameraFar` bounds the shadow bias's depth range when the host's map has no far plane.
HostLight hostLight(const volshadow::LightInput& light, const volshadow::ShadowMapInput& shadow,
                    double cameraFar);

}  // namespace vs::api
