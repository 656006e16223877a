#include "reference/surface_distance.hpp"

#include <cmath>

#include "core/error.hpp"
#include "reference/camera_rays.hpp"
#include "scene/light_projection.hpp"

namespace vs::reference {

SurfaceDistance noSurfaces() {
    return [](uint32_t, uint32_t, const glm::dvec3&, const glm::dvec3&) {
        return std::optional<double>();
    };
}

SurfaceDistance surfacesFromDistanceMap(FloatImage map, const scene::Camera& camera,
                                        DistanceMapKind kind) {
    checkImageShape(map, "camera distance map");
    if (map.channelCount() != 1) {
        fail("camera distance map has {} channels, expected 1", map.channelCount());
    }
    auto shared = std::make_shared<const FloatImage>(std::move(map));
    return [shared, camera, kind](uint32_t x, uint32_t y, const glm::dvec3&,
                                  const glm::dvec3& direction) -> std::optional<double> {
        const float value = shared->at(x, y, 0);
        if (!std::isfinite(value) || value < 0.0f || value >= 0.5f * scene::kNoOccluder) {
            return std::nullopt;
        }
        if (kind == DistanceMapKind::ViewDepth) {
            return static_cast<double>(value) / glm::dot(direction, camera.forward);
        }
        return static_cast<double>(value);
    };
}

SurfaceDistance surfacesFromGeometry(std::shared_ptr<const TriangleBvh> bvh,
                                     const scene::Camera& camera) {
    if (!bvh) {
        fail("surfacesFromGeometry: no triangle BVH");
    }
    return
        [bvh, camera](uint32_t, uint32_t, const glm::dvec3& origin, const glm::dvec3& direction) {
            return bvh->closestHit(origin, direction, nearPlaneDistance(camera, direction),
                                   farPlaneDistance(camera, direction));
        };
}

}  // namespace vs::reference
