// The reference image loop: pixels equal single-ray integrals, threads change nothing,
// progress reports every row, and a read-back distance map gives the same image as exact hits.

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <vector>

#include "core/error.hpp"
#include "reference/camera_rays.hpp"
#include "reference/geometric_visibility.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/triangle_bvh.hpp"

namespace {

using vs::reference::Triangle;

vs::scene::Scene roomScene() {
    vs::scene::Scene scene;
    scene.source = "renderer test";
    scene.camera.position = {0.0, 1.0, 6.0};
    scene.camera.forward = {0.0, 0.0, -1.0};
    scene.camera.up = {0.0, 1.0, 0.0};
    scene.camera.yfov = 0.9;
    scene.camera.zfar = 30.0;
    scene.light.type = vs::scene::LightType::Spot;
    scene.light.position = {0.5, 4.0, 0.0};
    scene.light.direction = glm::normalize(glm::dvec3(0.0, -1.0, -0.2));
    scene.light.innerConeAngle = 0.3;
    scene.light.outerConeAngle = 0.6;
    scene.light.intensity = {30.0, 25.0, 20.0};
    vs::scene::Medium medium;
    medium.sigmaS = {0.05, 0.06, 0.08};
    medium.sigmaA = {0.01, 0.01, 0.02};
    medium.g = 0.4;
    scene.medium = medium;
    scene.bounds = {{-5, 0, -5}, {5, 2, 5}, false};
    return scene;
}

std::shared_ptr<const vs::reference::TriangleBvh> roomGeometry() {
    std::vector<Triangle> t;
    const auto quad = [&t](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d) {
        t.push_back({a, b, c});
        t.push_back({a, c, d});
    };
    quad({-5, 0, -5}, {5, 0, -5}, {5, 0, 5}, {-5, 0, 5});  // floor
    quad({-1, 2, -1}, {1, 2, -1}, {1, 2, 1}, {-1, 2, 1});  // occluder
    return std::make_shared<const vs::reference::TriangleBvh>(std::move(t));
}

void expectSameImage(const vs::FloatImage& a, const vs::FloatImage& b, double relTol) {
    ASSERT_EQ(a.data.size(), b.data.size());
    for (size_t i = 0; i < a.data.size(); ++i) {
        EXPECT_NEAR(a.data[i], b.data[i], relTol * std::abs(b.data[i]) + 1e-30) << i;
    }
}

TEST(ReferenceRenderer, PixelsAreRayIntegralsAndThreadsAgree) {
    const vs::scene::Scene scene = roomScene();
    const auto bvh = roomGeometry();
    const vs::reference::GeometricVisibility visibility(scene.light, bvh);
    const vs::reference::SurfaceDistance surfaces =
        vs::reference::surfacesFromGeometry(bvh, scene.camera);
    const uint32_t w = 9;
    const uint32_t h = 7;
    vs::reference::IntegratorOptions options;
    std::vector<uint32_t> reports;
    const vs::reference::ReferenceImages two = vs::reference::renderReference(
        scene, w, h, surfaces, visibility, options, [&](uint32_t done, uint32_t total) {
            EXPECT_EQ(total, h);
            reports.push_back(done);
        });
    ASSERT_EQ(reports.size(), h);
    for (uint32_t i = 0; i < h; ++i) {
        EXPECT_EQ(reports[i], i + 1);
    }
    options.threads = 1;
    const vs::reference::ReferenceImages one =
        vs::reference::renderReference(scene, w, h, surfaces, visibility, options);
    EXPECT_EQ(one.scatter.data, two.scatter.data);
    EXPECT_EQ(one.errorEstimate.data, two.errorEstimate.data);

    // Pixel (x, y) is the integral of its own ray.
    for (const auto& [x, y] : {std::pair{4u, 3u}, std::pair{0u, 6u}, std::pair{8u, 0u}}) {
        const glm::dvec3 dir = vs::reference::cameraRayDirection(scene.camera, w, h, x, y);
        const auto hit = surfaces(x, y, scene.camera.position, dir);
        const double d = hit ? *hit : vs::reference::farPlaneDistance(scene.camera, dir);
        const vs::reference::RayIntegral ray =
            vs::reference::integrateRay(scene, scene.camera.position, dir, d, visibility, {});
        for (uint32_t c = 0; c < 3; ++c) {
            EXPECT_EQ(two.scatter.at(x, y, c), static_cast<float>(ray.scatter[c]));
            EXPECT_EQ(two.transmittance.at(x, y, c), static_cast<float>(ray.transmittance[c]));
            EXPECT_EQ(two.errorEstimate.at(x, y, c), static_cast<float>(ray.errorEstimate[c]));
        }
        EXPECT_EQ(two.distance.at(x, y, 0), static_cast<float>(d));
    }
    // The bottom rows see the floor, the top row the far plane.
    EXPECT_LT(two.distance.at(4, 6, 0), 20.0f);
    EXPECT_NEAR(two.distance.at(4, 0, 0),
                vs::reference::farPlaneDistance(
                    scene.camera, vs::reference::cameraRayDirection(scene.camera, w, h, 4, 0)),
                1e-4);

    // The same image from a read-back distance map (float distances: float-level agreement).
    const vs::reference::ReferenceImages fromMap = vs::reference::renderReference(
        scene, w, h, vs::reference::surfacesFromDistanceMap(two.distance, scene.camera), visibility,
        options);
    expectSameImage(fromMap.scatter, two.scatter, 1e-5);
}

TEST(ReferenceRenderer, DistanceMapConventions) {
    vs::scene::Camera camera;
    vs::FloatImage map = vs::FloatImage::make(2, 1, {"Z"});
    map.at(0, 0, 0) = 4.0f;
    map.at(1, 0, 0) = vs::scene::kNoOccluder;
    const glm::dvec3 dir = glm::normalize(glm::dvec3(0.6, 0.0, -0.8));
    const auto along = vs::reference::surfacesFromDistanceMap(map, camera);
    EXPECT_EQ(along(0, 0, {}, dir), 4.0);
    EXPECT_FALSE(along(1, 0, {}, dir).has_value());
    const auto depth = vs::reference::surfacesFromDistanceMap(
        map, camera, vs::reference::DistanceMapKind::ViewDepth);
    EXPECT_NEAR(*depth(0, 0, {}, dir), 5.0, 1e-12);  // depth 4 along forward, cos = 0.8
    EXPECT_THROW(
        vs::reference::surfacesFromDistanceMap(vs::FloatImage::make(2, 1, {"R", "G"}), camera),
        vs::Error);
}

TEST(ReferenceRenderer, WorkerErrorsReachTheCaller) {
    const vs::scene::Scene scene = roomScene();
    const vs::reference::AlwaysLit lit;
    const vs::reference::SurfaceDistance failing = [](uint32_t, uint32_t y, const glm::dvec3&,
                                                      const glm::dvec3&) -> std::optional<double> {
        if (y == 3) {
            vs::fail("read-back failed at row {}", y);
        }
        return std::nullopt;
    };
    EXPECT_THROW(vs::reference::renderReference(scene, 4, 6, failing, lit, {}), vs::Error);
}

}  // namespace
