#include "reference/visibility.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vs::reference {

ShadowMapVisibility::ShadowMapVisibility(scene::LightProjection projection, uint32_t size,
                                         std::vector<float> texels)
    : projection_(projection), size_(size), texels_(std::move(texels)) {
    if (size_ == 0 || texels_.size() != static_cast<size_t>(projection_.faces) * size_ * size_) {
        fail("ShadowMapVisibility: {} texels for a {}-face map of {}x{}", texels_.size(),
             projection_.faces, size_, size_);
    }
}

bool ShadowMapVisibility::lit(const glm::dvec3& point) const {
    return scene::litByShadowMap(projection_, size_, texels_, point);
}

double ShadowMapVisibility::sampleSpacing(const glm::dvec3& point) const {
    const double n = static_cast<double>(size_);
    const scene::LightProjection& p = projection_;
    if (p.type == scene::LightType::Directional) {
        // u = 0.5 + 0.5 dot(p, right) / radius: half a texel is radius / n of world length.
        return p.radius / n;
    }
    const glm::dvec3 d = point - p.origin;
    const double r = glm::length(d);
    if (p.type == scene::LightType::Spot) {
        // Map coordinate x' = x / z moves by |dx'| <= |delta| sqrt(1 + t^2) / z inside the map
        // (|x'| <= t = tanHalf), and z >= r / sqrt(1 + 2 t^2) there. Half a texel is t / n.
        const double t = p.tanHalf;
        const double z = std::max(glm::dot(d, p.forward), r / std::sqrt(1.0 + 2.0 * t * t));
        return t * z / (n * std::sqrt(1.0 + t * t));
    }
    // Cube face: |dx'| <= |delta| sqrt(2) / m with the major axis m >= r / sqrt(3); half a
    // texel of the [-1, 1] face is 1 / n.
    return r / (n * std::sqrt(6.0));
}

}  // namespace vs::reference
