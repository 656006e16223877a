// Command-line-style overrides on loaded scenes: what they change, how re-aiming keeps the
// frame upright, and that a refused override names its flag and leaves the scene alone.

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene/gltf_loader.hpp"
#include "scene/overrides.hpp"
#include "scene/scene_validation.hpp"
#include "scene_test_support.hpp"

namespace vs::scene {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double kTol = 1e-9;

Scene pointScene() {
    return loadScene(test::scenesDir() / "point_hierarchy.gltf");
}
Scene spotScene() {
    return loadScene(test::scenesDir() / "spot_projector.gltf");
}
Scene sunScene() {
    return loadScene(test::scenesDir() / "directional.gltf");
}

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected) {
    EXPECT_NEAR(glm::length(actual - expected), 0.0, kTol)
        << formatVec3(actual) << " vs " << formatVec3(expected);
}

/// The message of the refusal, or a test failure.
std::string refusal(Scene& scene, const SceneOverrides& o) {
    try {
        applyOverrides(scene, o);
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "the override was accepted";
    return {};
}

TEST(SceneOverrides, SigmaCreatesAMediumWhereThereIsNone) {
    Scene s = spotScene();
    ASSERT_FALSE(s.medium);
    applyOverrides(s, {.sigmaS = glm::dvec3(0.1, 0.2, 0.3)});
    ASSERT_TRUE(s.medium);
    expectNear(s.medium->sigmaS, {0.1, 0.2, 0.3});
    expectNear(s.medium->sigmaA, {0, 0, 0});
    EXPECT_EQ(s.medium->g, 0.0);
}

TEST(SceneOverrides, SigmaAndGChangeOnlyWhatIsGiven) {
    Scene s = pointScene();
    applyOverrides(s, {.sigmaA = glm::dvec3(0.5), .g = -0.4});
    ASSERT_TRUE(s.medium);
    expectNear(s.medium->sigmaS, {0.1, 0.2, 0.3});
    expectNear(s.medium->sigmaA, {0.5, 0.5, 0.5});
    EXPECT_EQ(s.medium->g, -0.4);
}

TEST(SceneOverrides, GOutOfRangeNamesTheFlagAndLeavesTheScene) {
    Scene s = pointScene();
    const std::string message = refusal(s, {.sigmaS = glm::dvec3(9.0), .g = 1.2});
    EXPECT_THAT(message, StartsWith("--g 1.2: |g| must be < 1"));
    EXPECT_THAT(message, HasSubstr("point_hierarchy.gltf"));
    expectNear(s.medium->sigmaS, {0.1, 0.2, 0.3});  // the valid --sigma-s was not applied
    EXPECT_EQ(s.medium->g, 0.3);
}

TEST(SceneOverrides, GNeedsAMedium) {
    Scene s = spotScene();
    EXPECT_THAT(refusal(s, {.g = 0.5}), StartsWith("--g 0.5: the scene has no medium"));
    applyOverrides(s, {.sigmaS = glm::dvec3(1.0), .g = 0.5});
    EXPECT_EQ(s.medium->g, 0.5);
}

TEST(SceneOverrides, NegativeSigmaIsRefused) {
    Scene s = pointScene();
    EXPECT_THAT(refusal(s, {.sigmaS = glm::dvec3(-1, 0, 0)}),
                StartsWith("--sigma-s -1,0,0: sigmaS must be >= 0"));
    EXPECT_THAT(refusal(s, {.sigmaA = glm::dvec3(0, NAN, 0)}),
                StartsWith("--sigma-a 0,nan,0: sigmaA must be finite"));
}

TEST(SceneOverrides, NoMediumRemovesItAndContradictsSigma) {
    Scene s = pointScene();
    EXPECT_THAT(refusal(s, {.sigmaS = glm::dvec3(1.0), .noMedium = true}),
                StartsWith("--no-medium: contradicts"));
    applyOverrides(s, {.noMedium = true});
    EXPECT_FALSE(s.medium);
}

TEST(SceneOverrides, CameraTargetReaimsKeepingUpUpright) {
    Scene s = pointScene();  // camera at (11,2,3) looking down -X, up +Y
    applyOverrides(s, {.cameraTarget = glm::dvec3(11, 2, -7)});
    expectNear(s.camera.forward, {0, 0, -1});
    expectNear(s.camera.up, {0, 1, 0});

    applyOverrides(s, {.cameraPosition = glm::dvec3(0.0), .cameraTarget = glm::dvec3(1, 1, 0)});
    expectNear(s.camera.position, {0, 0, 0});
    expectNear(s.camera.forward, glm::normalize(glm::dvec3(1, 1, 0)));
    expectNear(s.camera.up, glm::normalize(glm::dvec3(-1, 1, 0)));
    validateScene(s);
}

TEST(SceneOverrides, CameraTargetStraightUpTiltsTheFrame) {
    Scene s = pointScene();  // forward -X, up +Y: looking straight up, up becomes +X (back)
    applyOverrides(s, {.cameraTarget = glm::dvec3(11, 12, 3)});
    expectNear(s.camera.forward, {0, 1, 0});
    expectNear(s.camera.up, {1, 0, 0});
    validateScene(s);
}

TEST(SceneOverrides, CameraTargetAtTheCameraIsRefused) {
    Scene s = pointScene();
    const std::string message = refusal(s, {.cameraTarget = s.camera.position});
    EXPECT_THAT(message, StartsWith("--camera-target 11"));
    EXPECT_THAT(message, HasSubstr(": the target must differ from the camera position"));
}

TEST(SceneOverrides, CameraPlanesAndFieldOfView) {
    Scene s = pointScene();  // znear 0.1, zfar 50
    EXPECT_THAT(refusal(s, {.znear = 60.0}), StartsWith("--znear 60: zfar must be > znear (60)"));
    EXPECT_THAT(refusal(s, {.znear = 1.0, .zfar = 0.5}),
                StartsWith("--znear 1 --zfar 0.5: zfar must be > znear (1)"));
    EXPECT_THAT(refusal(s, {.znear = -1.0}), StartsWith("--znear -1: znear must be"));
    EXPECT_THAT(refusal(s, {.yfov = 3.5}), StartsWith("--yfov 3.5: yfov must be > 0 and < pi"));
    applyOverrides(s, {.yfov = 1.2, .znear = 60.0, .zfar = 70.0});
    EXPECT_EQ(s.camera.yfov, 1.2);
    EXPECT_EQ(s.camera.znear, 60.0);
    EXPECT_EQ(s.camera.zfar, 70.0);
}

TEST(SceneOverrides, LightDirectionReaims) {
    Scene s = spotScene();  // pointing down (0,-1,0) with up (0,0,-1)
    applyOverrides(s, {.lightDirection = glm::dvec3(2, 0, 0)});
    expectNear(s.light.direction, {1, 0, 0});
    expectNear(s.light.up, {0, 0, -1});

    Scene t = spotScene();  // re-aimed along its old up: the old forward tilts into up
    applyOverrides(t, {.lightDirection = glm::dvec3(0, 0, -1)});
    expectNear(t.light.direction, {0, 0, -1});
    expectNear(t.light.up, {0, 1, 0});

    EXPECT_THAT(refusal(t, {.lightDirection = glm::dvec3(0.0)}),
                StartsWith("--light-direction 0,0,0: must be non-zero"));
}

TEST(SceneOverrides, LightPositionIntensityAndCones) {
    Scene s = spotScene();
    applyOverrides(s, {.lightPosition = glm::dvec3(1, 2, 3),
                       .lightIntensity = glm::dvec3(4, 5, 6),
                       .spotInner = 0.1,
                       .spotOuter = 0.9});
    expectNear(s.light.position, {1, 2, 3});
    expectNear(s.light.intensity, {4, 5, 6});
    EXPECT_EQ(s.light.innerConeAngle, 0.1);
    EXPECT_EQ(s.light.outerConeAngle, 0.9);
    EXPECT_THAT(refusal(s, {.spotInner = 0.95}),
                StartsWith("--spot-inner 0.95: cone angles must satisfy 0 <= innerConeAngle < "
                           "outerConeAngle <= pi/2"));
    EXPECT_THAT(refusal(s, {.spotOuter = 2.0}), StartsWith("--spot-outer 2: cone angles"));
    EXPECT_THAT(refusal(s, {.lightIntensity = glm::dvec3(1, -1, 1)}),
                StartsWith("--light-intensity 1,-1,1: intensity must be >= 0"));
}

TEST(SceneOverrides, LightOverridesThatDoNotFitTheLightType) {
    Scene point = pointScene();
    EXPECT_THAT(refusal(point, {.spotInner = 0.1}),
                StartsWith("--spot-inner 0.1: only spot lights have cone angles (this light is "
                           "point)"));
    Scene sun = sunScene();
    EXPECT_THAT(refusal(sun, {.lightPosition = glm::dvec3(1.0)}),
                StartsWith("--light-position 1,1,1: a directional light has no position"));
}

TEST(SceneOverrides, ResultPassesTheLoaderRules) {
    Scene s = pointScene();
    applyOverrides(s, {.sigmaS = glm::dvec3(0.3),
                       .lightPosition = glm::dvec3(0, 5, 0),
                       .cameraPosition = glm::dvec3(0, 1, 10),
                       .cameraTarget = glm::dvec3(0, 1, 0),
                       .zfar = 80.0});
    EXPECT_NO_THROW(validateScene(s));
    expectNear(s.camera.forward, {0, 0, -1});
}

}  // namespace
}  // namespace vs::scene
