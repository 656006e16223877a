#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>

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

double distanceInside(const Bounds& bounds, const glm::dvec3& origin, const glm::dvec3& dir,
                      double tMax) {
    if (bounds.empty) {
        return 0.0;
    }
    double enter = 0.0, leave = tMax;
    for (int a = 0; a < 3; ++a) {
        if (dir[a] == 0.0) {
            if (origin[a] < bounds.min[a] || origin[a] > bounds.max[a]) {
                return 0.0;  // parallel to this slab and outside it
            }
            continue;
        }
        const double t1 = (bounds.min[a] - origin[a]) / dir[a];
        const double t2 = (bounds.max[a] - origin[a]) / dir[a];
        enter = std::max(enter, std::min(t1, t2));
        leave = std::min(leave, std::max(t1, t2));
    }
    return enter <= leave ? leave : 0.0;
}

}  // namespace vs::scene
