#include "minmax/fallback_march.hpp"

#include <vector>

namespace vs::minmax {

namespace {

reference::IntegratorOptions fallbackOptions() {
    reference::IntegratorOptions options;
    options.relativeTolerance = kFallbackTolerance;
    return options;
}

}  // namespace

FallbackMarch::FallbackMarch(const scene::Scene& scene, const ShadowMapView& shadowMap)
    : visibility_(*shadowMap.projection, shadowMap.size,
                  std::vector<float>(shadowMap.texels.begin(), shadowMap.texels.end())),
      integrator_(scene, fallbackOptions()) {}

glm::vec3 FallbackMarch::scatter(const glm::dvec3& eye, const glm::dvec3& v, double d) const {
    return glm::vec3(integrator_.integrate(eye, v, d, visibility_).scatter);
}

}  // namespace vs::minmax
