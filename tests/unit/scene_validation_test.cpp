// The shared scene rules and validateScene on scenes built in code.

#include <cmath>
#include <limits>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/scene_validation.hpp"
#include "scene_test_support.hpp"

namespace vs::scene {
namespace {

using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string validationError(const Scene& s) {
    try {
        validateScene(s);
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "validateScene accepted the scene";
    return {};
}

TEST(SceneValidation, Rules) {
    EXPECT_FALSE(yfovProblem(0.8));
    EXPECT_TRUE(yfovProblem(0.0));
    EXPECT_TRUE(yfovProblem(std::numbers::pi));
    EXPECT_TRUE(yfovProblem(kNaN));
    EXPECT_FALSE(znearProblem(1e-6));
    EXPECT_TRUE(znearProblem(0.0));
    EXPECT_FALSE(zfarProblem(0.1, 0.2));
    EXPECT_TRUE(zfarProblem(0.1, 0.1));
    EXPECT_TRUE(zfarProblem(0.1, kInf));
    EXPECT_FALSE(phaseGProblem(-0.999));
    EXPECT_TRUE(phaseGProblem(1.0));
    EXPECT_TRUE(phaseGProblem(-1.0));
    EXPECT_FALSE(nonNegativeProblem({0, 0, 0}, "x"));
    EXPECT_EQ(*nonNegativeProblem({0, -1, 0}, "sigmaS"), "sigmaS must be >= 0 in every channel");
    EXPECT_TRUE(nonNegativeProblem({0, kInf, 0}, "x"));
    EXPECT_FALSE(spotConeProblem(0.0, std::numbers::pi / 2));
    EXPECT_TRUE(spotConeProblem(0.3, 0.3));
    EXPECT_TRUE(spotConeProblem(-0.1, 0.3));
    EXPECT_TRUE(spotConeProblem(0.1, 1.6));
    EXPECT_TRUE(directionProblem({0, 0, 0}));
    EXPECT_TRUE(directionProblem({kNaN, 0, 1}));
    EXPECT_FALSE(directionProblem({0, 0, 1e-3}));
}

TEST(SceneValidation, LoadedScenesPass) {
    for (const char* file : {"point_hierarchy.gltf", "spot_projector.gltf", "directional.gltf"}) {
        EXPECT_NO_THROW(validateScene(loadScene(test::scenesDir() / file))) << file;
    }
}

TEST(SceneValidation, NamesSourceFieldAndProblem) {
    const Scene good = loadScene(test::scenesDir() / "point_hierarchy.gltf");

    Scene s = good;
    s.indices[4] = 99;
    EXPECT_THAT(validationError(s),
                HasSubstr("point_hierarchy.gltf: indices[4] = 99: out of range"));

    s = good;
    s.camera.up = {0, 0.9, 0.1};
    EXPECT_THAT(validationError(s), HasSubstr("camera.up"));

    s = good;
    s.camera.zfar = 0.05;
    EXPECT_THAT(validationError(s), HasSubstr("camera.zfar = 0.05: zfar must be > znear (0.1)"));

    s = good;
    s.medium->g = 1.0;
    EXPECT_THAT(validationError(s), HasSubstr("medium.g = 1: |g| must be < 1"));

    s = good;
    s.light.texture = 0;  // point light, and no textures
    EXPECT_THAT(validationError(s), HasSubstr("light.texture: only spot lights"));

    s = good;
    s.vertices[1].normal.x = static_cast<float>(kNaN);
    EXPECT_THAT(validationError(s), HasSubstr("vertices[1]"));

    s = good;
    s.draws[1].material = 7;
    EXPECT_THAT(validationError(s), HasSubstr("draws[1].material = 7"));

    s = good;
    s.draws[0].indexCount = 100;
    EXPECT_THAT(validationError(s), HasSubstr("draws[0]"));
}

}  // namespace
}  // namespace vs::scene
