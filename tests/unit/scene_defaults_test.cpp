// What volshadow supplies when a file lacks it (scene/scene_defaults.hpp): the framing rule
// against the frustum's planes and the projection of the bounding sphere, scale invariance of
// the camera, the light and the fog, and the default light's placement rules.

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/light_projection.hpp"
#include "scene/scene_defaults.hpp"
#include "scene/scene_validation.hpp"

namespace vs::scene {
namespace {

Bounds box(glm::dvec3 min, glm::dvec3 max) {
    return {min, max, false};
}

/// Bounds that differ in size, shape and place (the first is tests/data/scenes/box_on_plane).
std::vector<Bounds> someBounds() {
    return {box({-3, 0, -3}, {3, 1, 3}), box({-1, -1, -1}, {1, 1, 1}),
            box({10, 20, -5}, {10.5, 24, -4}), box({-1e-3, 0, 0}, {1e-3, 1e-3, 2e-3})};
}

constexpr double kAspects[] = {0.25, 0.5, 1.0, 4.0 / 3.0, 16.0 / 9.0, 3.0};

/// Points spread evenly over the unit sphere (a Fibonacci lattice).
std::vector<glm::dvec3> sphereDirections(int count) {
    std::vector<glm::dvec3> out;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double y = 1.0 - 2.0 * (i + 0.5) / count;
        const double ring = std::sqrt(1.0 - y * y);
        out.emplace_back(ring * std::cos(golden * i), y, ring * std::sin(golden * i));
    }
    return out;
}

/// Camera-space depth and normalised device coordinates (x scaled by the aspect, as
/// reference::cameraRayDirection writes them) of a world point.
struct Projected {
    double depth;
    glm::dvec2 ndc;
};
Projected project(const Camera& camera, double aspect, const glm::dvec3& point) {
    const glm::dvec3 right = glm::cross(camera.forward, camera.up);
    const glm::dvec3 d = point - camera.position;
    const double z = glm::dot(d, camera.forward);
    const double tanHalf = std::tan(0.5 * camera.yfov);
    return {z,
            {glm::dot(d, right) / (z * tanHalf * aspect), glm::dot(d, camera.up) / (z * tanHalf)}};
}

// Rounding in double precision of positions a few radii from the centre: 1e-9 relative is
// about 10^7 ulps of headroom, and still far below any visible miss (a pixel at 4096 wide is
// 5e-4 in NDC).
constexpr double kRel = 1e-9;

TEST(SceneDefaults, FramingTouchesTheLimitingFrustumPlanesAndClearsTheOthers) {
    for (const Bounds& bounds : someBounds()) {
        const Sphere sphere = boundingSphere(bounds);
        for (double aspect : kAspects) {
            const Camera c = frameBounds(bounds, aspect);
            validateCamera(c, "framed");
            const glm::dvec3 right = glm::cross(c.forward, c.up);
            const double halfY = 0.5 * c.yfov;
            const double halfX = std::atan(aspect * std::tan(halfY));
            // Outward normals of the four side planes through the eye; the sphere is inside a
            // plane when its centre lies at least r behind it.
            const glm::dvec3 toCentre = sphere.centre - c.position;
            const double top =
                glm::dot(toCentre, c.up * std::cos(halfY) - c.forward * std::sin(halfY));
            const double side =
                glm::dot(toCentre, right * std::cos(halfX) - c.forward * std::sin(halfX));
            const double r = sphere.radius;
            EXPECT_LE(top, -r * (1 - kRel)) << "aspect " << aspect;
            EXPECT_LE(side, -r * (1 - kRel)) << "aspect " << aspect;
            // It fits: the narrower field of view is the one it touches.
            EXPECT_NEAR(std::max(top, side), -r, r * kRel) << "aspect " << aspect;
            EXPECT_NEAR(glm::dot(toCentre, c.forward), glm::length(toCentre), r * kRel)
                << "looks at the centre";
        }
    }
}

TEST(SceneDefaults, FramedBoundingSphereProjectsInsideTheImage) {
    const std::vector<glm::dvec3> directions = sphereDirections(4000);
    for (const Bounds& bounds : someBounds()) {
        const Sphere sphere = boundingSphere(bounds);
        for (double aspect : kAspects) {
            const Camera c = frameBounds(bounds, aspect);
            double widest = 0.0;
            for (const glm::dvec3& w : directions) {
                const Projected p = project(c, aspect, sphere.centre + sphere.radius * w);
                EXPECT_GE(p.depth, c.znear);
                EXPECT_LE(p.depth, c.zfar);
                EXPECT_LE(std::abs(p.ndc.x), 1.0 + kRel) << "aspect " << aspect;
                EXPECT_LE(std::abs(p.ndc.y), 1.0 + kRel) << "aspect " << aspect;
                widest = std::max({widest, std::abs(p.ndc.x), std::abs(p.ndc.y)});
            }
            // 4000 samples lie within about 0.06 rad of the touching point, whose NDC is 1;
            // the sampled maximum is then above 0.99 (and the sphere does fill the image).
            EXPECT_GT(widest, 0.99) << "aspect " << aspect;
        }
    }
}

TEST(SceneDefaults, AThousandTimesLargerSceneIsFramedTheSame) {
    for (const Bounds& bounds : someBounds()) {
        const Bounds scaled = box(1000.0 * bounds.min, 1000.0 * bounds.max);
        for (double aspect : kAspects) {
            const Camera a = frameBounds(bounds, aspect);
            const Camera b = frameBounds(scaled, aspect);
            EXPECT_NEAR(glm::length(b.position - 1000.0 * a.position), 0.0,
                        1000.0 * glm::length(a.position) * kRel + 1e-9);
            EXPECT_NEAR(b.znear, 1000.0 * a.znear, 1000.0 * a.znear * kRel);
            EXPECT_NEAR(b.zfar, 1000.0 * a.zfar, 1000.0 * a.zfar * kRel);
            EXPECT_EQ(a.yfov, b.yfov);
            // The same picture: every corner lands on the same spot of the image.
            for (int i = 0; i < 8; ++i) {
                const glm::dvec3 corner((i & 1) ? bounds.max.x : bounds.min.x,
                                        (i & 2) ? bounds.max.y : bounds.min.y,
                                        (i & 4) ? bounds.max.z : bounds.min.z);
                const glm::dvec2 pa = project(a, aspect, corner).ndc;
                const glm::dvec2 pb = project(b, aspect, 1000.0 * corner).ndc;
                EXPECT_NEAR(glm::length(pa - pb), 0.0, kRel) << "corner " << i;
            }
        }
    }
}

TEST(SceneDefaults, FramingLooksDownFromPlusZ) {
    const Camera c = frameBounds(box({-1, -1, -1}, {1, 1, 1}), 1.0);
    EXPECT_NEAR(c.forward.x, 0.0, 1e-15);
    EXPECT_NEAR(c.forward.y, -std::sin(kFramingElevation), 1e-15);
    EXPECT_NEAR(c.forward.z, -std::cos(kFramingElevation), 1e-15);
    EXPECT_GT(c.up.y, 0.9);
    EXPECT_EQ(c.yfov, kFramingYfov);
}

TEST(SceneDefaults, EmptyAndPointBoundsFrameARadiusOfOne) {
    EXPECT_EQ(boundingSphere(Bounds{}).radius, 1.0);
    const Sphere point = boundingSphere(box({2, 3, 4}, {2, 3, 4}));
    EXPECT_EQ(point.radius, 1.0);
    EXPECT_EQ(point.centre, glm::dvec3(2, 3, 4));
    validateCamera(frameBounds(Bounds{}, 1.5), "empty");
}

TEST(SceneDefaults, FramingRefusesABadAspect) {
    for (double aspect : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        EXPECT_THROW((void)frameBounds(box({0, 0, 0}, {1, 1, 1}), aspect), Error) << aspect;
    }
}

TEST(SceneDefaults, DefaultLightIsAboveToTheSideAimedAtTheCentre) {
    for (const Bounds& bounds : someBounds()) {
        const Sphere sphere = boundingSphere(bounds);
        for (LightType type : {LightType::Point, LightType::Spot, LightType::Directional}) {
            const Light l = defaultLight(type, bounds);
            validateLight(l, 0, "default");
            const glm::dvec3 offset = l.position - sphere.centre;
            const double distance = glm::length(offset);
            EXPECT_NEAR(distance, kLightDistanceRadii * sphere.radius, sphere.radius * kRel);
            EXPECT_NEAR(offset.y / distance, std::sin(kLightElevation), kRel) << "above";
            EXPECT_GT(offset.x, 0.0) << "to the camera's right";
            EXPECT_GT(offset.z, 0.0) << "in front";
            EXPECT_NEAR(glm::length(l.direction + offset / distance), 0.0, kRel) << "aimed";
            // Irradiance at the centre is the same for every scale.
            const double irradiance = type == LightType::Directional
                                          ? l.intensity.x
                                          : l.intensity.x / (distance * distance);
            EXPECT_NEAR(irradiance, kLightIrradiance, kLightIrradiance * kRel);
            EXPECT_EQ(l.intensity.x, l.intensity.y);
            EXPECT_EQ(l.intensity.x, l.intensity.z);
        }
    }
}

TEST(SceneDefaults, DefaultSpotConeCoversTheBoundingSphere) {
    const std::vector<glm::dvec3> directions = sphereDirections(2000);
    for (const Bounds& bounds : someBounds()) {
        const Sphere sphere = boundingSphere(bounds);
        const Light l = defaultLight(LightType::Spot, bounds);
        EXPECT_NEAR(std::sin(l.innerConeAngle), 1.0 / kLightDistanceRadii, kRel);
        EXPECT_NEAR(l.outerConeAngle, kSpotOuterOverInner * l.innerConeAngle, kRel);
        double widest = 0.0;
        for (const glm::dvec3& w : directions) {
            const glm::dvec3 to = glm::normalize(sphere.centre + sphere.radius * w - l.position);
            widest = std::max(widest, std::acos(std::min(1.0, glm::dot(to, l.direction))));
        }
        EXPECT_LE(widest, l.innerConeAngle + kRel) << "fully lit inside the inner cone";
        EXPECT_GT(widest, 0.98 * l.innerConeAngle) << "and no wider than it needs";
    }
}

TEST(SceneDefaults, GivenPositionIsAimedAtTheCentreWithIntensityFromItsDistance) {
    const Bounds bounds = box({-1, -1, -1}, {1, 1, 1});
    const double r = std::sqrt(3.0);
    const Light l = defaultLight(LightType::Spot, bounds, {.position = glm::dvec3(0, 10, 0)});
    EXPECT_EQ(l.position, glm::dvec3(0, 10, 0));
    EXPECT_NEAR(glm::length(l.direction - glm::dvec3(0, -1, 0)), 0.0, kRel);
    EXPECT_NEAR(l.intensity.x, kLightIrradiance * 100.0, 1e-9);
    EXPECT_NEAR(std::sin(l.innerConeAngle), r / 10.0, kRel);
    validateLight(l, 0, "placed");
    // A spot inside the sphere gets the widest cone its shadow map takes.
    Scene inside;
    inside.bounds = bounds;
    inside.light = defaultLight(LightType::Spot, bounds, {.position = glm::dvec3(0.5, 0, 0)});
    validateLight(inside.light, 0, "inside");
    EXPECT_LE(inside.light.outerConeAngle, kMaxSpotMapHalfAngle);
    EXPECT_NO_THROW((void)makeLightProjection(inside));
    EXPECT_NEAR(inside.light.intensity.x, kLightIrradiance * r * r, 1e-9) << "floor at r";
}

TEST(SceneDefaults, GivenDirectionShinesThroughTheCentre) {
    const Bounds bounds = box({9, -1, -1}, {11, 1, 1});
    const double r = std::sqrt(3.0);
    const Light l = defaultLight(LightType::Point, bounds, {.direction = glm::dvec3(0, -2, 0)});
    EXPECT_NEAR(glm::length(l.position - glm::dvec3(10, kLightDistanceRadii * r, 0)), 0.0, kRel);
    EXPECT_NEAR(glm::length(l.direction - glm::dvec3(0, -1, 0)), 0.0, kRel);
    EXPECT_NEAR(glm::length(l.up - glm::dvec3(0, 0, 1)), 0.0, kRel) << "straight down: +Z up";
    const Light sun =
        defaultLight(LightType::Directional, bounds, {.direction = glm::dvec3(1, -1, 0)});
    EXPECT_NEAR(glm::length(sun.direction - glm::normalize(glm::dvec3(1, -1, 0))), 0.0, kRel);
    EXPECT_NEAR(sun.intensity.x, kLightIrradiance, 1e-12);
}

TEST(SceneDefaults, GivenIntensityIsKept) {
    const Light l = defaultLight(LightType::Spot, box({0, 0, 0}, {1, 1, 1}),
                                 {.intensity = glm::dvec3(1, 2, 3)});
    EXPECT_EQ(l.intensity, glm::dvec3(1, 2, 3));
}

TEST(SceneDefaults, DefaultLightRefusesABadPlacement) {
    const Bounds bounds = box({0, 0, 0}, {1, 1, 1});
    EXPECT_THROW(
        (void)defaultLight(LightType::Spot, bounds, {.position = glm::dvec3(std::nan(""), 0, 0)}),
        Error);
    EXPECT_THROW((void)defaultLight(LightType::Spot, bounds, {.direction = glm::dvec3(0.0)}),
                 Error);
    EXPECT_THROW((void)defaultLight(LightType::Spot, bounds, {.intensity = glm::dvec3(1, -1, 1)}),
                 Error);
}

TEST(SceneDefaults, DefaultFogHasTheSameOpticalDepthAtEveryScale) {
    for (const Bounds& bounds : someBounds()) {
        for (double scale : {1.0, 1000.0}) {
            const Bounds b = box(scale * bounds.min, scale * bounds.max);
            const Medium fog = defaultFog(b);
            validateMedium(fog, "fog");
            const double across = 2.0 * boundingSphere(b).radius;
            EXPECT_NEAR(fog.sigmaT().x * across, kFogOpticalDepth, 1e-12);
            EXPECT_NEAR(fog.sigmaS.x / fog.sigmaT().x, kFogAlbedo, 1e-12);
            EXPECT_EQ(fog.sigmaS.x, fog.sigmaS.z);
            EXPECT_EQ(fog.sigmaA.x, fog.sigmaA.y);
            EXPECT_EQ(fog.g, kFogG);
        }
    }
}

}  // namespace
}  // namespace vs::scene
