#pragma once
// The reference image: equation (1) for every pixel's camera ray, rows spread over threads.

#include <cstdint>
#include <functional>

#include "image/float_image.hpp"
#include "reference/ray_integrator.hpp"
#include "reference/surface_distance.hpp"
#include "reference/visibility.hpp"
#include "scene/scene.hpp"

namespace vs::reference {

struct ReferenceImages {
    FloatImage scatter;        ///< R, G, B: in-scattered radiance L(v)
    FloatImage transmittance;  ///< R, G, B: exp(-sigmaT d)
    FloatImage errorEstimate;  ///< R, G, B: bound on |scatter - exact| (see README.md)
    FloatImage distance;       ///< Z: d, where each ray was integrated to
};

/// Called with (rows done, total rows) after each row, one call at a time.
using ProgressFn = std::function<void(uint32_t doneRows, uint32_t totalRows)>;

/// One ray per pixel through its centre (camera_rays.hpp), from the eye to the first surface
/// that `distances` reports, else to the far plane. Uses options.threads worker threads; the
/// first exception from any of them is rethrown here.
ReferenceImages renderReference(const scene::Scene& scene, uint32_t width, uint32_t height,
                                const SurfaceDistance& distances, const Visibility& visibility,
                                const IntegratorOptions& options, const ProgressFn& progress = {});

}  // namespace vs::reference
