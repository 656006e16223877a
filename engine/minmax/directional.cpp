#include "minmax/directional.hpp"

#include <algorithm>
#include <cmath>

namespace vs::minmax {

float expm1Float(float x) {
    if (std::abs(x) < 0.1f) {
        return x * (1.0f + x * (0.5f + x * (1.0f / 6.0f + x * (1.0f / 24.0f + x / 120.0f))));
    }
    return std::exp(x) - 1.0f;
}

float henyeyGreensteinFloat(float g, float cosTheta) {
    const float denom = std::max(1.0f + g * g - 2.0f * g * cosTheta, 1e-6f);
    return (1.0f - g * g) / (4.0f * 3.14159265358979f * denom * std::sqrt(denom));
}

glm::vec3 directionalRun(const glm::vec3& scale, const glm::vec3& sigmaT, float sa, float sb) {
    glm::vec3 out(0.0f);
    for (int c = 0; c < 3; ++c) {
        const float k = sigmaT[c];
        if (k > 0.0f) {
            out[c] = scale[c] * std::exp(-k * sa) * -expm1Float(-k * (sb - sa)) / k;
        } else {
            out[c] = scale[c] * (sb - sa);
        }
    }
    return out;
}

DirectionalRay directionalRay(const scene::Scene& scene, const ColumnMapping<float>& columns,
                              float sinBeta, float cosBeta) {
    const scene::Medium medium = scene.medium.value_or(scene::Medium{});
    DirectionalRay ray;
    ray.scale = glm::vec3(medium.sigmaS * scene.light.intensity) *
                henyeyGreensteinFloat(float(medium.g), cosBeta);
    ray.sigmaT = glm::vec3(medium.sigmaT());
    ray.columns = columns;
    ray.sinBeta = sinBeta;
    return ray;
}

}  // namespace vs::minmax
