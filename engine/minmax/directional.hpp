#pragma once
// The directional light's lit-run integral (algorithm.md section 7): no SVD, a closed form.
// A lit run [h_a, h_b] of a ray at angle beta to l covers s in [h_a, h_b] / sin(beta) and adds
//   sigma_s rho(beta) E (exp(-sigma_t s_a) - exp(-sigma_t s_b)) / sigma_t
//   = sigma_s rho(beta) E exp(-sigma_t s_a) (-expm1(-sigma_t (s_b - s_a))) / sigma_t,
// the second form keeping thin media exact (-> sigma_s rho E (s_b - s_a) at sigma_t = 0).
// In float, with an expm1 the shaders can write (GLSL has none).

#include <glm/glm.hpp>

#include "minmax/epipolar_setup.hpp"
#include "scene/scene.hpp"

namespace vs::minmax {

/// expm1(x) in float: a 5-term Taylor series for |x| < 0.1 (relative error < 2e-9), else
/// exp(x) - 1 (relative error < 1e-6 there).
float expm1Float(float x);

/// Henyey-Greenstein in float, as shaders/common/lighting.glsl has it.
float henyeyGreensteinFloat(float g, float cosTheta);

/// The run integral per channel: `scale` = sigma_s rho(beta) E, s_a <= s_b distances.
glm::vec3 directionalRun(const glm::vec3& scale, const glm::vec3& sigmaT, float sa, float sb);

/// What every lit run of one camera ray shares: the scale sigma_s rho(beta) E (cos(theta) =
/// v . l = cos(beta)), sigma_t, and the way from a column coordinate to the distance s:
/// s = columns.end(x) / sin(beta), as the shaders' addRun.
struct DirectionalRay {
    glm::vec3 scale{0.0f};
    glm::vec3 sigmaT{0.0f};
    ColumnMapping<float> columns;
    float sinBeta = 1.0f;

    /// The run [a, b] in column coordinates.
    glm::vec3 run(float a, float b) const {
        return directionalRun(scale, sigmaT, columns.end(a) / sinBeta, columns.end(b) / sinBeta);
    }
};

DirectionalRay directionalRay(const scene::Scene& scene, const ColumnMapping<float>& columns,
                              float sinBeta, float cosBeta);

}  // namespace vs::minmax
