// The reference's light model and camera rays at hand-checked values: phase function, spot
// falloff, projector texture, pixel ray directions.

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "reference/camera_rays.hpp"
#include "reference/light_model.hpp"

namespace {

using vs::reference::kPi;

TEST(ReferenceLightModel, HenyeyGreensteinIsNormalisedAndIsotropicAtZero) {
    EXPECT_EQ(vs::reference::henyeyGreenstein(0.0, 0.3), 1.0 / (4.0 * kPi));
    for (const double g : {-0.7, 0.0, 0.3, 0.9}) {
        // 2 pi integral_{-1}^{1} rho(mu) dmu = 1, by composite Simpson over mu.
        const int n = 20000;
        double sum = 0.0;
        for (int i = 0; i <= n; ++i) {
            const double mu = -1.0 + 2.0 * i / n;
            const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
            sum += w * vs::reference::henyeyGreenstein(g, mu);
        }
        EXPECT_NEAR(2.0 * kPi * sum * (2.0 / n) / 3.0, 1.0, 1e-7) << "g = " << g;
    }
    // Forward scattering (cos theta = 1) dominates for g > 0.
    EXPECT_GT(vs::reference::henyeyGreenstein(0.5, 1.0),
              vs::reference::henyeyGreenstein(0.5, -1.0));
    EXPECT_DOUBLE_EQ(vs::reference::henyeyGreenstein(0.5, 1.0), (1 - 0.25) / (4 * kPi * 0.125));
}

TEST(ReferenceLightModel, ScatteringCosineIsForwardWhenLightRunsIntoTheEye) {
    // The ray looks along -z; light travelling along +z comes straight at the eye.
    EXPECT_EQ(vs::reference::scatteringCosine({0, 0, 1}, {0, 0, -1}), 1.0);
    EXPECT_EQ(vs::reference::scatteringCosine({0, 0, -1}, {0, 0, -1}), -1.0);
}

vs::scene::Light spotLight(double inner, double outer) {
    vs::scene::Light light;
    light.type = vs::scene::LightType::Spot;
    light.position = {0, 0, 0};
    light.direction = {0, 0, -1};
    light.innerConeAngle = inner;
    light.outerConeAngle = outer;
    return light;
}

glm::dvec3 atAngle(double angle) {
    return {std::sin(angle), 0.0, -std::cos(angle)};
}

TEST(ReferenceLightModel, SpotFalloffAtKnownAngles) {
    const vs::scene::Light light = spotLight(0.2, 0.5);
    EXPECT_EQ(vs::reference::spotFalloff(light, atAngle(0.0)), 1.0);
    EXPECT_EQ(vs::reference::spotFalloff(light, atAngle(0.15)), 1.0);
    const double t = (std::cos(0.35) - std::cos(0.5)) / (std::cos(0.2) - std::cos(0.5));
    EXPECT_NEAR(vs::reference::spotFalloff(light, atAngle(0.35)), t * t, 1e-14);
    EXPECT_EQ(vs::reference::spotFalloff(light, atAngle(0.6)), 0.0);
    EXPECT_EQ(vs::reference::spotFalloff(light, {0, 0, 1}), 0.0);
    // inner == outer: the scale is capped at 1 / 0.001, a steep but continuous edge.
    const vs::scene::Light hard = spotLight(0.5, 0.5);
    const double c = std::cos(0.5);
    const double cd = c + 0.0005;
    const double expected = std::pow((cd - c) / 0.001, 2.0);
    const glm::dvec3 w(std::sqrt(1.0 - cd * cd), 0.0, -cd);
    EXPECT_NEAR(vs::reference::spotFalloff(hard, w), expected, 1e-9);
    vs::scene::Light point = light;
    point.type = vs::scene::LightType::Point;
    EXPECT_EQ(vs::reference::spotFalloff(point, {0, 0, 1}), 1.0);
}

// A 2 x 2 projector: texel (i, j) has colour (i + 1, j + 1, 10 (i + 2 j) + 1).
vs::scene::Scene projectorScene(double outer) {
    vs::scene::Scene scene;
    scene.source = "projector test";
    scene.light = spotLight(0.0, outer);
    scene.light.up = {0, 1, 0};
    scene.light.texture = 0;
    vs::scene::Texture texture;
    texture.name = "2x2";
    texture.width = 2;
    texture.height = 2;
    for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 2; ++i) {
            texture.rgba.insert(texture.rgba.end(),
                                {float(i + 1), float(j + 1), float(10 * (i + 2 * j) + 1), 1.0f});
        }
    }
    scene.textures.push_back(texture);
    return scene;
}

// Unit direction that lands on map coordinates (u, v); the frame is right = +x, up = +y,
// forward = -z for this light.
glm::dvec3 towardsUv(double u, double v, double tanOuter) {
    const double x = (2.0 * u - 1.0) * tanOuter;
    const double y = (1.0 - 2.0 * v) * tanOuter;
    return glm::normalize(glm::dvec3(x, y, -1.0));
}

void expectColour(const glm::dvec3& got, const glm::dvec3& want) {
    EXPECT_NEAR(got.x, want.x, 1e-12);
    EXPECT_NEAR(got.y, want.y, 1e-12);
    EXPECT_NEAR(got.z, want.z, 1e-12);
}

TEST(ReferenceLightModel, ProjectorTextureAtKnownDirections) {
    const double outer = 0.6;
    const double t = std::tan(outer);
    const vs::reference::LightModel model(projectorScene(outer));
    // Texel centres: u, v = 0.25 or 0.75 give the texel itself.
    expectColour(model.projectorFactor(towardsUv(0.25, 0.25, t)), {1, 1, 1});
    expectColour(model.projectorFactor(towardsUv(0.75, 0.25, t)), {2, 1, 11});
    expectColour(model.projectorFactor(towardsUv(0.25, 0.75, t)), {1, 2, 21});
    expectColour(model.projectorFactor(towardsUv(0.75, 0.75, t)), {2, 2, 31});
    // The centre is the average of all four; halfway between two texels their average.
    expectColour(model.projectorFactor(towardsUv(0.5, 0.5, t)), {1.5, 1.5, 16});
    expectColour(model.projectorFactor(towardsUv(0.5, 0.25, t)), {1.5, 1, 6});
    // Clamp to edge: between the border and the first texel centre, the texel itself.
    expectColour(model.projectorFactor(towardsUv(0.05, 0.1, t)), {1, 1, 1});
    // Outside the map and behind the light: nothing.
    expectColour(model.projectorFactor(towardsUv(1.2, 0.5, t)), {0, 0, 0});
    expectColour(model.projectorFactor({0, 0, 1}), {0, 0, 0});
    // The angular factor multiplies falloff and texture: on the axis the falloff is 1.
    expectColour(model.angularFactor({0, 0, -1}), {1.5, 1.5, 16});
    // Incident radiance at distance 2 on the axis, no medium: I0 T / r^2.
    expectColour(model.incidentRadiance({0, 0, -2}, glm::dvec3(0.0)),
                 glm::dvec3(1.5, 1.5, 16) / 4.0);
}

TEST(ReferenceLightModel, ProjectorTextureFollowsTheLightUpVector) {
    // Rotating the light's up by 90 degrees about its axis swaps the map's axes.
    vs::scene::Scene scene = projectorScene(0.6);
    scene.light.up = {1, 0, 0};  // right becomes cross(forward, up) = cross(-z, x) = -y
    const double t = std::tan(0.6);
    const vs::reference::LightModel model(scene);
    // u = 0.25 (left half) now lies along +y: the world direction (0, +, -1).
    const glm::dvec3 w = glm::normalize(glm::dvec3(0.0, 0.5 * t, -1.0));
    const glm::dvec3 got = model.projectorFactor(w);
    expectColour(got, {1, 1.5, 11});  // u = 0.25, v = 0.5: texels (0, 0) and (0, 1)
}

TEST(ReferenceCameraRays, CentrePixelOfOddImageLooksAlongForward) {
    vs::scene::Camera camera;
    camera.forward = glm::normalize(glm::dvec3(1, -1, 0.5));
    camera.up =
        glm::normalize(glm::cross(glm::cross(camera.forward, glm::dvec3(0, 1, 0)), camera.forward));
    const glm::dvec3 d = vs::reference::cameraRayDirection(camera, 7, 5, 3, 2);
    EXPECT_NEAR(glm::length(d - camera.forward), 0.0, 1e-15);
    EXPECT_NEAR(vs::reference::farPlaneDistance(camera, d), camera.zfar, 1e-12);
}

TEST(ReferenceCameraRays, CornerPixelByHand) {
    vs::scene::Camera camera;            // looking down -z, +y up, right = +x
    camera.yfov = 2.0 * std::atan(0.5);  // tan(yfov / 2) = 0.5
    const uint32_t w = 4;
    const uint32_t h = 2;
    // Pixel (0, 0): ndc = (0.5 / 4 * 2 - 1, 1 - 0.5 / 2 * 2) = (-0.75, 0.5); aspect 2.
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-0.75 * 0.5 * 2.0, 0.5 * 0.5, -1.0));
    const glm::dvec3 d = vs::reference::cameraRayDirection(camera, w, h, 0, 0);
    EXPECT_NEAR(glm::length(d - expected), 0.0, 1e-15);
    EXPECT_GT(d.y, 0.0);  // row 0 is the top
    // Bottom-right pixel mirrors it.
    const glm::dvec3 e = vs::reference::cameraRayDirection(camera, w, h, 3, 1);
    EXPECT_NEAR(glm::length(e - glm::dvec3(-expected.x, -expected.y, expected.z)), 0.0, 1e-15);
    EXPECT_NEAR(vs::reference::farPlaneDistance(camera, d), camera.zfar / -d.z, 1e-12);
    EXPECT_THROW(vs::reference::cameraRayDirection(camera, w, h, 4, 0), vs::Error);
    EXPECT_THROW(vs::reference::farPlaneDistance(camera, {0, 0, 1}), vs::Error);
}

}  // namespace
