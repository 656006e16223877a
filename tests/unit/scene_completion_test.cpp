// Files as most glTF assets are (scene/scene_completion.hpp): without a camera (framed),
// without a light (refused naming --light, or given one of each type), and with several
// lights (--light-index picks one; out of range names the count).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene/gltf_loader.hpp"
#include "scene/scene_completion.hpp"
#include "scene/scene_defaults.hpp"
#include "scene/scene_validation.hpp"
#include "scene_test_support.hpp"

namespace vs::scene {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

SceneFile boxOnPlane() {
    return loadSceneFile(test::scenesDir() / "box_on_plane.gltf");
}
SceneFile threeLights() {
    return loadSceneFile(test::scenesDir() / "three_lights.gltf");
}

/// The message of the refusal, or a test failure.
std::string refusal(SceneFile file, const CompletionOptions& options) {
    try {
        (void)completeScene(std::move(file), options);
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "completed, but a refusal was expected";
    return {};
}

void expectSameLight(const Light& a, const Light& b) {
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.direction, b.direction);
    EXPECT_EQ(a.intensity, b.intensity);
    EXPECT_EQ(a.innerConeAngle, b.innerConeAngle);
    EXPECT_EQ(a.outerConeAngle, b.outerConeAngle);
}

TEST(SceneCompletion, AFileWithoutCameraOrLightLoadsAsAFile) {
    const SceneFile f = boxOnPlane();
    EXPECT_FALSE(f.hasCamera);
    EXPECT_TRUE(f.lights.empty());
    EXPECT_FALSE(f.scene.medium);
    EXPECT_EQ(f.scene.draws.size(), 2u);
    EXPECT_EQ(f.scene.indices.size(), 6u + 36u);
    EXPECT_EQ(f.scene.bounds.min, glm::dvec3(-3, 0, -3));
    EXPECT_EQ(f.scene.bounds.max, glm::dvec3(3, 1, 3));
}

TEST(SceneCompletion, WithoutALightTheRefusalNamesTheFlag) {
    EXPECT_THAT(refusal(boxOnPlane(), {}),
                AllOf(StartsWith((test::scenesDir() / "box_on_plane.gltf").string() + ": "),
                      HasSubstr("no light: no node of scenes[0] has a KHR_lights_punctual light"),
                      HasSubstr("add one with --light point|spot|directional")));
}

TEST(SceneCompletion, WithoutACameraTheBoundsAreFramedForTheAspect) {
    for (double aspect : {0.5, 16.0 / 9.0}) {
        const CompletedScene c =
            completeScene(boxOnPlane(), {.aspect = aspect, .addLight = LightType::Point});
        const Camera framed = frameBounds(c.scene.bounds, aspect);
        EXPECT_EQ(c.scene.camera.position, framed.position);
        EXPECT_EQ(c.scene.camera.forward, framed.forward);
        EXPECT_EQ(c.scene.camera.znear, framed.znear);
        EXPECT_EQ(c.scene.camera.zfar, framed.zfar);
        ASSERT_EQ(c.notes.size(), 2u);
        EXPECT_THAT(c.notes[1], AllOf(HasSubstr("box_on_plane.gltf: no camera: framing the "
                                                "bounds (centre 0,0.5,0, radius 4.272)"),
                                      HasSubstr("--camera-position")));
    }
}

TEST(SceneCompletion, LightFlagAddsEachType) {
    for (LightType type : {LightType::Point, LightType::Spot, LightType::Directional}) {
        const CompletedScene c = completeScene(boxOnPlane(), {.addLight = type});
        expectSameLight(c.scene.light, defaultLight(type, c.scene.bounds));
        validateScene(c.scene);
        ASSERT_FALSE(c.notes.empty());
        EXPECT_THAT(c.notes[0], HasSubstr(fmt::format("--light {}: added a {} light",
                                                      toString(type), toString(type))));
        EXPECT_THAT(c.notes[0], Not(HasSubstr("not used")));
    }
}

TEST(SceneCompletion, AddedLightFollowsTheGivenPlacement) {
    const CompletedScene c = completeScene(
        boxOnPlane(),
        {.addLight = LightType::Spot, .placement = {.position = glm::dvec3(0, 8, 0)}});
    EXPECT_EQ(c.scene.light.position, glm::dvec3(0, 8, 0));
    EXPECT_NEAR(glm::length(c.scene.light.direction - glm::dvec3(0, -1, 0)), 0.0, 1e-12);
    EXPECT_THAT(c.notes[0], HasSubstr("at 0,8,0"));
    EXPECT_THAT(refusal(boxOnPlane(),
                        {.addLight = LightType::Spot, .placement = {.direction = glm::dvec3(0.0)}}),
                StartsWith("--light-direction 0,0,0: must be non-zero"));
    // The note tells the intensity the light gets.
    const CompletedScene dim = completeScene(
        boxOnPlane(),
        {.addLight = LightType::Point, .placement = {.intensity = glm::dvec3(5, 6, 7)}});
    EXPECT_EQ(dim.scene.light.intensity, glm::dvec3(5, 6, 7));
    EXPECT_THAT(dim.notes[0], HasSubstr("I0 5,6,7"));
    EXPECT_THAT(refusal(boxOnPlane(), {.addLight = LightType::Spot,
                                       .placement = {.intensity = glm::dvec3(-1, 0, 0)}}),
                StartsWith("--light-intensity -1,0,0: intensity must be >= 0"));
}

TEST(SceneCompletion, AFileCameraIsKeptAndALightAdded) {
    test::TempDir dir;
    test::Json doc = test::readJson(test::scenesDir() / "point_hierarchy.gltf");
    doc["nodes"][3].erase("extensions");
    const auto file = dir.write("camera_only.gltf", doc);
    EXPECT_THAT(refusal(loadSceneFile(file), {}), HasSubstr("--light point|spot|directional"));
    const CompletedScene c = completeScene(loadSceneFile(file), {.addLight = LightType::Spot});
    const Scene original = loadScene(test::scenesDir() / "point_hierarchy.gltf");
    EXPECT_EQ(c.scene.camera.position, original.camera.position);
    EXPECT_EQ(c.scene.camera.forward, original.camera.forward);
    EXPECT_EQ(c.scene.light.type, LightType::Spot);
    ASSERT_EQ(c.notes.size(), 1u) << "no framing note";
}

TEST(SceneCompletion, AFileWithOneLightAndACameraNeedsNoNote) {
    const CompletedScene c =
        completeScene(loadSceneFile(test::scenesDir() / "spot_projector.gltf"), {});
    EXPECT_TRUE(c.notes.empty());
    expectSameLight(c.scene.light, loadScene(test::scenesDir() / "spot_projector.gltf").light);
    EXPECT_THAT(
        refusal(loadSceneFile(test::scenesDir() / "spot_projector.gltf"), {.lightIndex = 1}),
        AllOf(StartsWith("--light-index 1: out of range"),
              HasSubstr("spot_projector.gltf has 1 light (0 to 0)")));
}

TEST(SceneCompletion, SeveralLightsAreListedInTraversalOrder) {
    const SceneFile f = threeLights();
    ASSERT_EQ(f.lights.size(), 3u);
    EXPECT_EQ(f.lights[0].node, 2);
    EXPECT_EQ(f.lights[0].definition, 1u);
    EXPECT_EQ(f.lights[0].light.type, LightType::Spot);
    EXPECT_EQ(f.lights[1].node, 1);
    EXPECT_EQ(f.lights[1].definition, 2u);
    EXPECT_EQ(f.lights[1].light.type, LightType::Point);
    EXPECT_EQ(f.lights[2].node, 0);
    EXPECT_EQ(f.lights[2].definition, 0u);
    EXPECT_EQ(f.lights[2].light.type, LightType::Directional);
}

TEST(SceneCompletion, LightIndexZeroIsTheDefaultAndTheNoteNamesTheFlag) {
    for (std::optional<uint32_t> index : {std::optional<uint32_t>{}, std::optional<uint32_t>{0}}) {
        const CompletedScene c = completeScene(threeLights(), {.lightIndex = index});
        EXPECT_EQ(c.scene.light.type, LightType::Spot);
        EXPECT_NEAR(glm::length(c.scene.light.position - glm::dvec3(0, 3, 0)), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(c.scene.light.direction - glm::dvec3(0, -1, 0)), 0.0, 1e-12);
        EXPECT_EQ(c.scene.light.intensity, glm::dvec3(30.0));
        EXPECT_EQ(c.scene.light.outerConeAngle, 0.6);
        ASSERT_EQ(c.notes.size(), 2u) << "the lights and the framing";
        EXPECT_THAT(c.notes[0],
                    AllOf(HasSubstr("three_lights.gltf: 3 lights; using light 0 (nodes[2], spot, "
                                    "extensions.KHR_lights_punctual.lights[1])"),
                          HasSubstr("--light-index N picks another")));
    }
    // loadScene's rule is the first visited light too.
    test::TempDir dir;
    test::Json doc = test::readJson(test::scenesDir() / "three_lights.gltf");
    doc["nodes"].push_back({{"name", "camera"}, {"camera", 0}, {"translation", {0, 1, 6}}});
    doc["scenes"][0]["nodes"].push_back(4);
    doc["cameras"] = {{{"type", "perspective"},
                       {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 50.0}}}}};
    expectSameLight(loadScene(dir.write("with_camera.gltf", doc)).light,
                    completeScene(threeLights(), {}).scene.light);
}

TEST(SceneCompletion, LightIndexOnePicksTheSecondVisited) {
    const CompletedScene c = completeScene(threeLights(), {.lightIndex = 1});
    EXPECT_EQ(c.scene.light.type, LightType::Point);
    EXPECT_EQ(c.scene.light.position, glm::dvec3(1, 2, 0));
    EXPECT_NEAR(glm::length(c.scene.light.intensity - glm::dvec3(12.0, 9.6, 7.2)), 0.0, 1e-12);
    EXPECT_THAT(c.notes[0], HasSubstr("using light 1 (nodes[1], point, "
                                      "extensions.KHR_lights_punctual.lights[2])"));
    EXPECT_EQ(completeScene(threeLights(), {.lightIndex = 2}).scene.light.type,
              LightType::Directional);
}

TEST(SceneCompletion, LightIndexOutOfRangeNamesTheCount) {
    EXPECT_THAT(refusal(threeLights(), {.lightIndex = 3}),
                AllOf(StartsWith("--light-index 3: out of range: "),
                      HasSubstr("three_lights.gltf has 3 lights (0 to 2)")));
    // Without any light the missing light is the problem, whatever the index.
    EXPECT_THAT(refusal(boxOnPlane(), {.lightIndex = 0}), HasSubstr("no light"));
}

TEST(SceneCompletion, LightFlagReplacesTheFileLightsAndContradictsAnIndex) {
    const CompletedScene c = completeScene(threeLights(), {.addLight = LightType::Point});
    EXPECT_EQ(c.scene.light.type, LightType::Point);
    EXPECT_THAT(c.notes[0], HasSubstr("the file's 3 lights are not used"));
    EXPECT_THAT(refusal(threeLights(), {.addLight = LightType::Spot, .lightIndex = 1}),
                StartsWith("--light-index 1: contradicts --light spot"));
}

TEST(SceneCompletion, LoadSceneStillRequiresTheFileCameraAndLight) {
    EXPECT_THAT(test::loadError(test::scenesDir() / "box_on_plane.gltf"),
                HasSubstr("box_on_plane.gltf: no camera: no node of scenes[0] has a "
                          "perspective camera"));
    EXPECT_THAT(test::loadError(test::scenesDir() / "three_lights.gltf"), HasSubstr("no camera"));
}

}  // namespace
}  // namespace vs::scene
