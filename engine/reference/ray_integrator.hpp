#pragma once
// Equation (1) of algorithm.md for one camera ray, in double precision, to a stated tolerance
// with an error estimate. See README.md for the scheme.

#include <cstdint>

#include <glm/glm.hpp>

#include "reference/light_model.hpp"
#include "reference/visibility.hpp"
#include "scene/scene.hpp"

namespace vs::reference {

struct IntegratorOptions {
    /// Quadrature target per channel, relative to the ray's in-scattered radiance.
    double relativeTolerance = 1e-6;
    double absoluteTolerance = 0.0;
    /// Budget of interval splits per ray; past it the result is returned unconverged (its
    /// error estimate still says how far off it may be).
    uint32_t maxSubdivisions = 20000;
    /// Visibility sampling for point-query visibilities (those without litIntervals).
    uint32_t minVisibilitySamples = 8192;
    uint32_t maxVisibilitySamples = 1u << 20;
    /// Transition brackets: this fraction of min(ray length, distance to the light).
    double transitionTolerance = 1e-10;
    /// renderReference only: worker threads over image rows.
    uint32_t threads = 2;
};

struct RayIntegral {
    glm::dvec3 scatter{0.0};        ///< L(v), in-scattered radiance per channel
    glm::dvec3 transmittance{1.0};  ///< exp(-sigmaT d)
    /// Bound on |scatter - exact|: quadrature error plus, per located visibility transition,
    /// the integrand's largest value on the bracket times its width.
    glm::dvec3 errorEstimate{0.0};
    double distance = 0.0;  ///< d, the ray's length
    // Diagnostics.
    uint32_t litIntervals = 0;
    uint32_t transitions = 0;  ///< located by bisection (0 for exact visibilities)
    uint32_t visibilitySamples = 0;
    uint32_t evaluations = 0;  ///< integrand evaluations
    bool converged = true;     ///< the quadrature met its tolerance within the budget
};

/// Prepared once per scene and options; integrate() is const and thread-safe.
class RayIntegrator {
public:
    RayIntegrator(const scene::Scene& scene, const IntegratorOptions& options);

    /// `dir` is normalised here; `distance` >= 0 is where the ray ends (first surface or far
    /// plane), measured from `origin` (the eye).
    RayIntegral integrate(const glm::dvec3& origin, const glm::dvec3& dir, double distance,
                          const Visibility& visibility) const;

    const LightModel& lightModel() const { return light_; }

private:
    LightModel light_;
    IntegratorOptions options_;
    glm::dvec3 sigmaS_{0.0};
    glm::dvec3 sigmaT_{0.0};
    double g_ = 0.0;
};

RayIntegral integrateRay(const scene::Scene& scene, const glm::dvec3& origin, const glm::dvec3& dir,
                         double distance, const Visibility& visibility,
                         const IntegratorOptions& options);

}  // namespace vs::reference
