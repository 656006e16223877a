#pragma once
// Exact light visibility against the scene's triangles (no shadow map): the reference that the
// shadow-map visibility is judged against.

#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "reference/triangle_bvh.hpp"
#include "reference/visibility.hpp"
#include "scene/scene.hpp"

namespace vs::reference {

class GeometricVisibility final : public Visibility {
public:
    GeometricVisibility(const scene::Light& light, std::shared_ptr<const TriangleBvh> bvh);

    /// A segment from `point` to the light (a ray along -direction for a directional light)
    /// against every triangle.
    bool lit(const glm::dvec3& point) const override;

    /// Exact: inside the plane through the ray and the light, each triangle is a segment whose
    /// shadow on the ray is one interval (three linear inequalities in s); the lit part is the
    /// complement of their union.
    std::optional<std::vector<Interval>> litIntervals(const glm::dvec3& origin,
                                                      const glm::dvec3& dir,
                                                      double distance) const override;

    /// The shadowed intervals before merging, one per occluding triangle piece (for tests).
    std::vector<Interval> shadowIntervals(const glm::dvec3& origin, const glm::dvec3& dir,
                                          double distance) const;

private:
    std::vector<Interval> lineShadows(const glm::dvec3& origin, const glm::dvec3& dir,
                                      double distance) const;

    scene::Light light_;
    std::shared_ptr<const TriangleBvh> bvh_;
    double sceneScale_ = 1.0;
};

}  // namespace vs::reference
