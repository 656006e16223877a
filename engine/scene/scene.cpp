#include "scene/scene.hpp"

namespace vs::scene {

std::optional<LightType> lightTypeNamed(std::string_view name) {
    for (LightType type : {LightType::Point, LightType::Spot, LightType::Directional}) {
        if (name == toString(type)) {
            return type;
        }
    }
    return std::nullopt;
}

Sphere boundingSphere(const Bounds& bounds) {
    if (bounds.empty) {
        return {};
    }
    const double radius = 0.5 * glm::length(bounds.max - bounds.min);
    return {0.5 * (bounds.min + bounds.max), radius > 0.0 ? radius : 1.0};
}

std::array<glm::dvec3, 8> corners(const Bounds& bounds) {
    std::array<glm::dvec3, 8> out;
    for (int i = 0; i < 8; ++i) {
        out[i] = {(i & 1) != 0 ? bounds.max.x : bounds.min.x,
                  (i & 2) != 0 ? bounds.max.y : bounds.min.y,
                  (i & 4) != 0 ? bounds.max.z : bounds.min.z};
    }
    return out;
}

}  // namespace vs::scene
