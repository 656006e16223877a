#pragma once
// Closed forms of equation (1) for the cases algorithm.md derives them (sections 2, 3 and 7):
// the checks that the numerical integrator, and the GPU passes, are tested against.

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vs::reference {

/// The epipolar triangle eye E, light x_L, point P at angle gamma (at the light) on a camera ray
/// at angle beta (at the eye) from the light, |x_L - E| = D (algorithm.md section 2).
struct EpipolarPoint {
    double eyeDistance = 0.0;    ///< s = D sin(gamma) / sin(beta + gamma)
    double lightDistance = 0.0;  ///< d_l = D sin(beta) / sin(beta + gamma)
    double theta = 0.0;          ///< phase angle beta + gamma
};
EpipolarPoint epipolarPoint(double lightDistanceFromEye, double beta, double gamma);

/// gamma_end = atan2(d sin(beta), D - d cos(beta)): the angle at the light that the ray's
/// first d units subtend.
double subtendedAngle(double lightDistanceFromEye, double cosBeta, double sinBeta, double d);

/// gamma_end / (D sin(beta)), finite as beta -> 0 or pi (limit d / (D (D - d cos beta))), and
/// +infinity for a ray that runs through the light.
double subtendedAngleOverHeight(double lightDistanceFromEye, double cosBeta, double sinBeta,
                                double d);

/// Unshadowed point light, isotropic phase, sigma_t -> 0 (algorithm.md section 3):
/// sigma_s I0 gamma_end / (4 pi D sin(beta)), per channel. Ignores the medium's extinction.
/// Throws unless the scene has a point light and a medium.
glm::dvec3 thinMediumPointLight(const scene::Scene& scene, const glm::dvec3& origin,
                                const glm::dvec3& dir, double distance);

/// Directional light, ray lit over its whole length [0, d] (section 7):
/// sigma_s rho(beta) E (1 - exp(-sigma_t d)) / sigma_t, with expm1 so that thin media keep
/// their digits (-> sigma_s rho E d as sigma_t -> 0). Throws unless the light is directional.
glm::dvec3 directionalFullyLit(const scene::Scene& scene, const glm::dvec3& dir, double distance);

/// The same for a lit stretch [a, b] of the ray:
/// sigma_s rho(beta) E (exp(-sigma_t a) - exp(-sigma_t b)) / sigma_t.
glm::dvec3 directionalLitStretch(const scene::Scene& scene, const glm::dvec3& dir, double a,
                                 double b);

}  // namespace vs::reference
