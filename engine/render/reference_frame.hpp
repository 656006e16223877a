#pragma once
// The CPU reference as a render method: the GPU renders the shadow map and the camera's
// surface distances, the CPU integrates equation (1) per pixel in double precision with the
// same shadow map for visibility (engine/reference). The read-back inputs and the AOV
// composition serve every CPU method (incremental_frame.hpp).

#include <vector>

#include "image/float_image.hpp"
#include "reference/surface_distance.hpp"
#include "render/render_settings.hpp"
#include "render/renderer.hpp"
#include "scene/light_projection.hpp"

namespace vs::render {

struct ReferenceInputs {
    const scene::Scene& scene;
    const scene::LightProjection& projection;
    const RenderSettings& settings;
    std::vector<float> surfaceDistance;  ///< width * height, 0 = no surface
    std::vector<float> shadowMap;        ///< faces * size * size; empty without geometry
    std::vector<float> surfaceRadiance;  ///< width * height * 4 (for the final AOV)
};

/// Where each camera ray ends: the read-back surface distances (0 = no surface: the far plane).
reference::SurfaceDistance readBackSurfaces(const ReferenceInputs& inputs);

/// The requested AOV of a CPU method's images: scatter, transmittance, or the final radiance
/// surface * transmittance + scatter.
FloatImage composeAov(const ReferenceInputs& inputs, FloatImage scatter, FloatImage transmittance);

/// The requested AOV. `relativeErrorEstimate` (if given) receives the integrator's error
/// bound summed over the image, relative to the summed scatter: sum(estimate) / sum(scatter).
FloatImage renderReferenceFrame(const ReferenceInputs& inputs, const ProgressFn& progress,
                                double* relativeErrorEstimate = nullptr);

}  // namespace vs::render
