// The effect detection that decides a frame's passes (engine/effect/effect_detection.hpp):
// which media scatter, and whether anything can cast a shadow into the light's view of the
// visible volume, on scenes where the answer is known by construction. A missed shadow would
// drop a visible shadow from the picture; the GPU tests (effect_culling_test.cpp) check that
// the culled graph's image equals the full one's where it finds none.

#include <gtest/gtest.h>

#include "effect/effect_detection.hpp"
#include "support/test_scenes.hpp"

namespace vs::test {
namespace {

constexpr double kAspect = 4.0 / 3.0;

bool shadows(const scene::Scene& scene) {
    return effect::detectEffects(scene, effect::CasterBoxes(scene), kAspect).shadows;
}

void moveGeometry(scene::Scene& s, glm::vec3 offset) {
    for (scene::Vertex& v : s.vertices) {
        v.position += offset;
    }
    updateBounds(s);
}

TEST(EffectDetection, AnOccluderWhoseShadowIsInViewCastsShadows) {
    for (scene::LightType type :
         {scene::LightType::Point, scene::LightType::Spot, scene::LightType::Directional}) {
        EXPECT_TRUE(shadows(occluderScene(type))) << toString(type);
        EXPECT_TRUE(shadows(facingScene(type))) << toString(type);
    }
}

TEST(EffectDetection, AnOccluderBelowTheViewCastsNone) {
    for (scene::LightType type :
         {scene::LightType::Point, scene::LightType::Spot, scene::LightType::Directional}) {
        EXPECT_FALSE(shadows(overOccluderScene(type))) << toString(type);
    }
}

TEST(EffectDetection, AnOccluderRaisedIntoTheViewCastsShadows) {
    // Half a unit below the light: between the light and the points below it that the
    // camera sees.
    for (scene::LightType type :
         {scene::LightType::Point, scene::LightType::Spot, scene::LightType::Directional}) {
        scene::Scene s = overOccluderScene(type);
        moveGeometry(s, {0.0f, 0.0f, 2.5f});
        EXPECT_TRUE(shadows(s)) << toString(type);
    }
}

TEST(EffectDetection, AnOccluderOutsideTheSpotConeCastsNone) {
    // In plain view, three units to the side of the cone's axis: the cone (0.6 rad from a
    // light three units up) is 2.05 wide at its plane, so the occluder sees no light ray.
    scene::Scene s = occluderScene(scene::LightType::Spot);
    moveGeometry(s, {0.0f, 3.0f, 0.0f});
    s.camera.position = {5.0, 1.5, 1.5};
    aimCamera(s.camera, glm::dvec3(0.0, 1.5, 0.5) - s.camera.position);
    EXPECT_FALSE(shadows(s));
    // The same occluder under a point light shadows the volume below it.
    s.light.type = scene::LightType::Point;
    EXPECT_TRUE(shadows(s));
}

TEST(EffectDetection, ALightAlongThePlaneOfTheOccluderReachesTheViewPastIt) {
    scene::Scene s = overOccluderScene(scene::LightType::Directional);
    s.light.direction = {-1.0, 0.0, 0.0};  // from behind the camera, past the occluder
    EXPECT_TRUE(shadows(s));
}

TEST(EffectDetection, AProjectorTextureKeepsTheShadowedPasses) {
    // The unshadowed passes have no texture lookup.
    scene::Scene s = overOccluderScene(scene::LightType::Spot);
    s.textures.push_back({"projector", 1, 1, {1.0f, 1.0f, 1.0f, 1.0f}});
    s.light.texture = 0;
    EXPECT_TRUE(shadows(s));
}

TEST(EffectDetection, WithoutGeometryNothingCastsShadows) {
    EXPECT_FALSE(shadows(emptyScene()));
}

TEST(EffectDetection, OnlyAMediumThatScattersScatters) {
    scene::Scene s = occluderScene(scene::LightType::Point);
    const effect::CasterBoxes boxes(s);
    EXPECT_TRUE(effect::detectEffects(s, boxes, kAspect).scattering);
    s.medium->sigmaS = {0.0, 0.0, 0.0};
    EXPECT_FALSE(effect::detectEffects(s, boxes, kAspect).scattering);
    s.medium->sigmaS = {0.0, 0.0, 1e-3};  // one channel is enough
    EXPECT_TRUE(effect::detectEffects(s, boxes, kAspect).scattering);
    s.medium.reset();
    EXPECT_FALSE(effect::detectEffects(s, boxes, kAspect).scattering);
}

TEST(EffectDetection, CasterBoxesHoldEveryTriangle) {
    // 600 triangles: three boxes of 256, 256 and 88, together round all the geometry.
    scene::Scene s = occluderScene(scene::LightType::Point);
    s.indices.clear();
    for (int i = 0; i < 600; ++i) {
        s.indices.insert(s.indices.end(), {0, 1, uint32_t(2 + i % 2)});
    }
    s.vertices[2].position = {5.0f, 5.0f, 1.0f};
    const effect::CasterBoxes boxes(s);
    ASSERT_EQ(boxes.boxes().size(), 3u);
    for (const scene::Bounds& box : boxes.boxes()) {
        EXPECT_FALSE(box.empty);
        EXPECT_EQ(box.max.x, 5.0);
        EXPECT_EQ(box.min.x, -0.5);
    }
}

}  // namespace
}  // namespace vs::test
