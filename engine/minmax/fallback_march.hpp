#pragma once
// The near-epipole fallback of the CPU methods on the rectified map (the min-max emulation and
// incremental integration): pixels that rayMarched() picks are integrated by the reference
// integrator against the same shadow map, to a relative tolerance of kFallbackTolerance, so
// their error is ~0 beside the method's and a seam test measures the method's side alone.
// (The GPU uses its ray-march pass there.)

#include <glm/glm.hpp>

#include "minmax/rectify_cpu.hpp"
#include "reference/ray_integrator.hpp"
#include "reference/visibility.hpp"
#include "scene/scene.hpp"

namespace vs::minmax {

inline constexpr double kFallbackTolerance = 1e-4;

class FallbackMarch {
public:
    FallbackMarch(const scene::Scene& scene, const ShadowMapView& shadowMap);

    /// In-scattered radiance of the camera ray from `eye` along the unit `v`, `d` long.
    /// Thread-safe.
    glm::vec3 scatter(const glm::dvec3& eye, const glm::dvec3& v, double d) const;

private:
    reference::ShadowMapVisibility visibility_;
    reference::RayIntegrator integrator_;
};

}  // namespace vs::minmax
