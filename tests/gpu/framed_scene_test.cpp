// A glTF model as most assets are, with neither a camera nor a light (the box on a plane of
// tests/data/scenes/box_on_plane.gltf), completed as `volshadow render --light spot` does it
// (scene/scene_completion.hpp): the framed image holds the box's shadow, the lit plane has the
// radiance the default light's rule promises, and nothing is NaN, with or without the default
// fog.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "reference/camera_rays.hpp"
#include "render/renderer.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/scene_completion.hpp"
#include "scene/scene_defaults.hpp"

namespace vs::test {
namespace {

// The file's geometry: a unit box standing on the plane y = 0, which spans x, z in [-3, 3].
constexpr double kPlaneHalf = 3.0;
constexpr glm::dvec3 kBoxMin(-0.5, 0.0, -0.5);
constexpr glm::dvec3 kBoxMax(0.5, 1.0, 0.5);
constexpr double kPlaneAlbedo = 0.8;

/// Entry distance of the ray o + t d (t in (0, tMax)) into the box grown by `grow`, if any.
std::optional<double> hitBox(const glm::dvec3& o, const glm::dvec3& d, double tMax, double grow) {
    double enter = 0.0;
    double leave = tMax;
    for (int a = 0; a < 3; ++a) {
        const double lo = kBoxMin[a] - grow;
        const double hi = kBoxMax[a] + grow;
        if (std::abs(d[a]) < 1e-300) {
            if (o[a] < lo || o[a] > hi) {
                return std::nullopt;
            }
            continue;
        }
        double t0 = (lo - o[a]) / d[a];
        double t1 = (hi - o[a]) / d[a];
        if (t0 > t1) {
            std::swap(t0, t1);
        }
        enter = std::max(enter, t0);
        leave = std::min(leave, t1);
    }
    return enter <= leave ? std::optional<double>(enter) : std::nullopt;
}

class FramedScene : public GpuTest {};

TEST_F(FramedScene, BoxOnPlaneWithAnAddedSpotShowsItsShadowInTheFrame) {
    constexpr uint32_t kWidth = 256;
    constexpr uint32_t kHeight = 192;
    const auto file = std::filesystem::path(VOLSHADOW_TEST_DIR) / "data/scenes/box_on_plane.gltf";
    const scene::CompletedScene completed = scene::completeScene(
        scene::loadSceneFile(file),
        {.aspect = double(kWidth) / kHeight, .addLight = scene::LightType::Spot});
    const scene::Scene& s = completed.scene;
    ASSERT_FALSE(s.medium);

    render::RenderSettings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.shadowSize = 512;
    render::Renderer renderer(context(), s);
    const FloatImage image = renderer.render(settings).image;
    ASSERT_EQ(countNonFinite(image), 0u);

    // Classify the plane's pixels on the CPU. Margins: the shadow map's texel at the box is
    // about 2 tan(outer) D / 512 = 0.023 units, and its comparison bias 2e-3 of a 15-unit
    // depth range another 0.03; points whose shadow ray passes within 0.1 of the box's faces
    // are left out, so only pixels whose state no texel or bias can change are counted.
    constexpr double kMargin = 0.1;
    const scene::Light& light = s.light;
    const double toCentre = glm::length(light.position - scene::boundingSphere(s.bounds).centre);
    const double intensity = scene::kLightIrradiance * toCentre * toCentre;
    int lit = 0;
    int shadowed = 0;
    double worstLitError = 0.0;
    double brightestShadowed = 0.0;
    for (uint32_t y = 0; y < kHeight; ++y) {
        for (uint32_t x = 0; x < kWidth; ++x) {
            const glm::dvec3 d = reference::cameraRayDirection(s.camera, kWidth, kHeight, x, y);
            const glm::dvec3 o = s.camera.position;
            if (d.y >= 0.0) {
                continue;
            }
            const double tPlane = -o.y / d.y;
            const glm::dvec3 p = o + tPlane * d;
            if (std::max(std::abs(p.x), std::abs(p.z)) > kPlaneHalf - kMargin ||
                hitBox(o, d, tPlane, kMargin)) {
                continue;  // off the plane, near its edge, or on (or near) the box
            }
            const glm::dvec3 toLight = light.position - p;
            const double distance = glm::length(toLight);
            const glm::dvec3 w = toLight / distance;
            const double radiance = image.data[image.index(x, y, 0)];
            if (hitBox(p, w, distance, -kMargin)) {
                ++shadowed;
                brightestShadowed = std::max(brightestShadowed, radiance);
            } else if (!hitBox(p, w, distance, kMargin) &&
                       std::acos(-glm::dot(w, light.direction)) < light.innerConeAngle) {
                ++lit;
                // Inside the inner cone nothing falls off: albedo / pi * I0 / D^2 * cos, with
                // I0 as defaultLight's rule promises it (irradiance 2 pi at the centre).
                const double expected =
                    kPlaneAlbedo / std::numbers::pi * intensity / (distance * distance) * w.y;
                worstLitError = std::max(worstLitError, std::abs(radiance / expected - 1.0));
            }
        }
    }
    // The shadow falls to the left of the box, away from the light (above, right, in front).
    // Worked out with the same classification in double precision (and no GPU), the frame
    // holds 91 such pixels and 5161 lit ones (the sphere round a flat model is mostly empty:
    // the plane fills 11% of the image); half of each is required, so that the bounds leave
    // room for a rule tweak but not for a shadow or a light outside the frame.
    std::cout << "box_on_plane, added spot: " << shadowed << " shadowed and " << lit
              << " lit plane pixels, worst lit radiance error " << worstLitError << "\n";
    EXPECT_GE(shadowed, 45);
    EXPECT_GE(lit, 2580);
    // No ambient light and no medium: a shadowed surface is black.
    EXPECT_EQ(brightestShadowed, 0.0);
    // float32 shading against the double-precision formula at the pixel centre's plane point,
    // which the rasterised point matches up to float rounding: measured 3.5e-7, bound 1e-5
    // (a few float32 ulps per operation of the shading, with headroom).
    EXPECT_LT(worstLitError, 1e-5);

    // The viewer's default fog on the same scene scatters light into every ray and keeps
    // the image finite.
    scene::Scene foggy = s;
    foggy.medium = scene::defaultFog(s.bounds);
    render::Renderer foggyRenderer(context(), foggy);
    settings.aov = render::Aov::Scatter;
    settings.steps = 64;
    const FloatImage scatter = foggyRenderer.render(settings).image;
    ASSERT_EQ(countNonFinite(scatter), 0u);
    EXPECT_GT(*std::max_element(scatter.data.begin(), scatter.data.end()), 0.0f);
}

}  // namespace
}  // namespace vs::test
