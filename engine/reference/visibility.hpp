#pragma once
// Light visibility V of equation (1): whether a point of the medium sees the light. Purely
// geometric: a spot light's cone is not visibility (its falloff is 0 outside the cone).
//
// A Visibility answers point queries; one that can also list the lit stretches of a camera ray
// exactly (litIntervals) lets the integrator skip sampling and bisection.

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "scene/light_projection.hpp"

namespace vs::reference {

/// [begin, end] along a ray, in distance from its origin.
struct Interval {
    double begin = 0.0;
    double end = 0.0;
};

class Visibility {
public:
    virtual ~Visibility() = default;

    /// Whether `point` sees the light.
    virtual bool lit(const glm::dvec3& point) const = 0;

    /// A world-space length around `point` over which V is expected to change at most once
    /// (the shadow map's texel footprint, say); the sampler steps no further than this.
    /// Infinity: no hint, the integrator's fixed sample count alone decides.
    virtual double sampleSpacing(const glm::dvec3& /*point*/) const {
        return std::numeric_limits<double>::infinity();
    }

    /// The lit part of origin + s dir, s in [0, distance], as sorted disjoint intervals, when
    /// this visibility knows it exactly; std::nullopt makes the integrator sample lit().
    virtual std::optional<std::vector<Interval>> litIntervals(const glm::dvec3& /*origin*/,
                                                              const glm::dvec3& /*dir*/,
                                                              double /*distance*/) const {
        return std::nullopt;
    }
};

/// No occluders: every point sees the light.
class AlwaysLit final : public Visibility {
public:
    bool lit(const glm::dvec3&) const override { return true; }
    std::optional<std::vector<Interval>> litIntervals(const glm::dvec3&, const glm::dvec3&,
                                                      double distance) const override {
        return std::vector<Interval>{{0.0, distance}};
    }
};

/// The read-back shadow map, tested exactly as the GPU does (scene::litByShadowMap).
class ShadowMapVisibility final : public Visibility {
public:
    /// `texels`: faces * size * size distances, the layout of scene/light_projection.hpp.
    ShadowMapVisibility(scene::LightProjection projection, uint32_t size,
                        std::vector<float> texels);

    bool lit(const glm::dvec3& point) const override;
    /// Half a texel's footprint at `point`, bounded over the map so that no sampling step
    /// moves more than half a texel in map coordinates.
    double sampleSpacing(const glm::dvec3& point) const override;

    const scene::LightProjection& projection() const { return projection_; }
    uint32_t size() const { return size_; }

private:
    scene::LightProjection projection_;
    uint32_t size_ = 0;
    std::vector<float> texels_;
};

}  // namespace vs::reference
