// The renderer end to end on scenes built in code: both forms of the ray march agree, the
// ray march converges to the CPU reference (same shadow map) at the rate its step size
// predicts, the AOVs are consistent, and the graph holds only the passes a scene needs.

#include <cmath>
#include <iostream>
#include <utility>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "image/tonemap.hpp"
#include "reference/camera_rays.hpp"
#include "render/renderer.hpp"
#include "support/pass_forms.hpp"
#include "support/test_scenes.hpp"

namespace vs::test {
namespace {

render::RenderSettings smallSettings(render::Method method, render::Aov aov, uint32_t steps) {
    render::RenderSettings s;
    s.width = 48;
    s.height = 36;
    s.method = method;
    s.aov = aov;
    s.steps = steps;
    s.shadowSize = 256;
    return s;
}

double relativeL1(const FloatImage& a, const FloatImage& reference) {
    EXPECT_EQ(countNonFinite(a), 0u);
    EXPECT_EQ(countNonFinite(reference), 0u);
    return compareImages(a, reference).relativeL1;
}

class Render : public GpuTest {};

TEST_F(Render, FragmentAndComputeRayMarchAgree) {
    for (scene::LightType type :
         {scene::LightType::Point, scene::LightType::Spot, scene::LightType::Directional}) {
        const scene::Scene s = occluderScene(type);
        render::Renderer renderer(context(), s);
        render::RenderSettings settings =
            smallSettings(render::Method::Raymarch, render::Aov::Scatter, 128);
        const render::FrameResult fragment = renderer.render(settings);
        settings.path = fg::PassForm::Compute;
        const render::FrameResult compute = renderer.render(settings);
        EXPECT_TRUE(ranInForm(fragment, "raymarch", fg::PassForm::Fragment));
        EXPECT_TRUE(ranInForm(compute, "raymarch", fg::PassForm::Compute));
        // The same shader function in both forms: only the JIT's float contraction differs.
        EXPECT_LT(relativeL1(compute.image, fragment.image), 1e-5) << scene::toString(type);
    }
}

// Without occluders the integrand is smooth and the midpoint rule converges as h^2; with an
// occluder the visibility steps make it first order (h). Errors are against the CPU
// reference on the same shadow map.
void expectConvergence(const scene::Scene& s, double minRatio, double maxRatio) {
    render::Renderer renderer(gpuContext(), s);
    const FloatImage reference =
        renderer.render(smallSettings(render::Method::Reference, render::Aov::Scatter, 1)).image;
    std::vector<double> errors;
    for (uint32_t steps : {32u, 64u, 128u, 256u}) {
        errors.push_back(relativeL1(
            renderer.render(smallSettings(render::Method::Raymarch, render::Aov::Scatter, steps))
                .image,
            reference));
    }
    for (size_t i = 0; i + 1 < errors.size(); ++i) {
        const double ratio = errors[i] / errors[i + 1];
        EXPECT_GT(ratio, minRatio) << s.source << " steps " << (32 << i) << " errors " << errors[i]
                                   << " -> " << errors[i + 1];
        EXPECT_LT(ratio, maxRatio) << s.source << " steps " << (32 << i);
    }
    EXPECT_LT(errors.back(), 0.02) << s.source;
    std::cout << s.source << " ray-march error vs reference at 32..256 steps:";
    for (double e : errors) {
        std::cout << " " << e;
    }
    std::cout << "\n";
}

TEST_F(Render, RayMarchConvergesQuadraticallyWithoutOccluders) {
    // The light off screen, so no ray passes close to it: the integrand is smooth along
    // every ray and the midpoint rule is in its h^2 regime from 32 steps on.
    scene::Scene s = emptyScene();
    s.light.position = {3.0, 0.0, -4.0};
    expectConvergence(s, 3.5, 4.5);
}

TEST_F(Render, RayMarchConvergesLinearlyThroughShadows) {
    // Between first order (ratio 2, every ray crosses a shadow edge) and second order
    // (ratio 4, where the edges' share of the error is still small).
    expectConvergence(occluderScene(scene::LightType::Spot), 1.6, 4.5);
}

// The composite's identity, final = surface x transmittance + scatter, per sample, against a
// surface radiance that no composite made: the same scene without a medium gives the surface
// lit without extinction (S0), the camera pass attenuates the point light's light on its way by
// exp(-sigma_t |x - x_L|), and the surface point x is where the transmittance AOV says the ray
// ends (T = exp(-sigma_t len)).
TEST_F(Render, FinalIsSurfaceTimesTransmittancePlusScatter) {
    const scene::Scene s = occluderScene(scene::LightType::Point);
    scene::Scene dry = s;
    dry.medium.reset();
    render::Renderer renderer(context(), s);
    render::Renderer dryRenderer(context(), dry);
    const auto aov = [](render::Renderer& r, render::Aov which) {
        FloatImage image = r.render(smallSettings(render::Method::Raymarch, which, 64)).image;
        EXPECT_EQ(countNonFinite(image), 0u) << render::toString(which);
        return image;
    };
    const FloatImage finalImage = aov(renderer, render::Aov::Final);
    const FloatImage scatter = aov(renderer, render::Aov::Scatter);
    const FloatImage transmittance = aov(renderer, render::Aov::Transmittance);
    const FloatImage unattenuatedSurface = aov(dryRenderer, render::Aov::Final);
    const glm::dvec3 sigmaT = s.medium->sigmaS + s.medium->sigmaA;
    size_t surfacePixels = 0;
    double worst = 0.0;
    for (uint32_t y = 0; y < finalImage.height; ++y) {
        for (uint32_t x = 0; x < finalImage.width; ++x) {
            const glm::dvec3 v =
                reference::cameraRayDirection(s.camera, finalImage.width, finalImage.height, x, y);
            surfacePixels += unattenuatedSurface.at(x, y, 0) > 0.0f ? 1 : 0;
            for (uint32_t c = 0; c < 3; ++c) {
                const double t = transmittance.at(x, y, c);
                ASSERT_GT(t, 0.0);
                ASSERT_LE(t, 1.0);
                const glm::dvec3 surfacePoint = s.camera.position - v * (std::log(t) / sigmaT[c]);
                const double lightDistance = glm::length(surfacePoint - s.light.position);
                const double surface =
                    unattenuatedSurface.at(x, y, c) * std::exp(-sigmaT[c] * lightDistance);
                const double expected = surface * t + scatter.at(x, y, c);
                worst = std::max(worst, std::abs(finalImage.at(x, y, c) - expected) / expected);
            }
        }
    }
    std::cout << "final against surface x transmittance + scatter: worst relative " << worst
              << " over " << surfacePixels << " surface pixels\n";
    EXPECT_GT(surfacePixels, 50u) << "the lit plate (86 of the 1728 pixels) should show";
    // Measured 2.4e-7: the float rounding of the shaders' exp and products and of the test's
    // log; a term missing from the identity changes final by the transmittance's 1 - T (about
    // a half here) or the scatter's share of it.
    EXPECT_LT(worst, 2e-6);
}

TEST_F(Render, GpuToneMapGivesTheCpuCodes) {
    const scene::Scene s = occluderScene(scene::LightType::Spot);
    render::Renderer renderer(context(), s);
    render::RenderSettings settings =
        smallSettings(render::Method::Raymarch, render::Aov::Final, 32);
    settings.display = true;
    settings.exposure = 4.0f;
    const render::FrameResult frame = renderer.render(settings);
    ASSERT_EQ(frame.display.size(), frame.image.data.size());
    int worst = 0;
    size_t nonBlack = 0;
    for (size_t i = 0; i < frame.display.size(); ++i) {
        const int cpu = toneMapToSrgb8(frame.image.data[i], ToneMap{.exposure = 4.0f});
        worst = std::max(worst, std::abs(cpu - int(frame.display[i])));
        nonBlack += frame.display[i] > 0 ? 1 : 0;
    }
    // GPU UNORM conversion and pow() may round differently from the CPU by one code.
    EXPECT_LE(worst, 1);
    EXPECT_GT(nonBlack, frame.display.size() / 4);
    EXPECT_NE(frame.graphText.find("\"tonemap\""), std::string::npos);
}

TEST_F(Render, GraphHoldsOnlyThePassesTheSceneNeeds) {
    auto passes = [&](const scene::Scene& s, render::Aov aov) {
        render::Renderer renderer(context(), s);
        return renderer.describeGraph(smallSettings(render::Method::Raymarch, aov, 16), false);
    };
    const std::string point = passes(occluderScene(scene::LightType::Point), render::Aov::Final);
    EXPECT_NE(point.find("\"shadow-map +x\""), std::string::npos) << point;
    EXPECT_NE(point.find("\"raymarch\""), std::string::npos);
    EXPECT_NE(point.find("\"composite\""), std::string::npos);
    EXPECT_EQ(point.find("\"transmittance\""), std::string::npos)
        << "the final AOV's composite writes no transmittance image: " << point;

    // The transmittance is exp(-sigma_t d): its composite reads no scattering.
    const std::string transmittance =
        passes(occluderScene(scene::LightType::Point), render::Aov::Transmittance);
    EXPECT_NE(transmittance.find("\"composite\""), std::string::npos) << transmittance;
    EXPECT_NE(transmittance.find("\"raymarch\" fragment: no pass reads"), std::string::npos)
        << "the raymarch pass should be culled: " << transmittance;
    EXPECT_EQ(transmittance.find("\"final\""), std::string::npos) << transmittance;

    const std::string empty = passes(emptyScene(), render::Aov::Scatter);
    EXPECT_EQ(empty.find("shadow-map"), std::string::npos) << empty;
    EXPECT_EQ(empty.find("\"composite\""), std::string::npos) << "scatter AOV needs no composite";

    scene::Scene dry = occluderScene(scene::LightType::Spot);
    dry.medium.reset();
    const std::string noMedium = passes(dry, render::Aov::Final);
    EXPECT_EQ(noMedium.find("raymarch"), std::string::npos) << noMedium;
}

TEST_F(Render, IncrementalMatchesTheReferenceOnTheReadBackMap) {
    // --method incremental through the renderer: the same read-back shadow map and camera
    // distances as --method reference, the AOVs composed alike (transmittance: the same
    // exp(-sigma_t d)); the empty scene (no geometry)
    // takes the stand-in map where nothing occludes. Bounds: the scatter AOV's measured error
    // (the larger of the two) times 1.5, the empty scene's times 2; the method itself is
    // bounded in tests/unit/minmax_incremental_test.cpp.
    const std::pair<scene::Scene, double> cases[] = {
        {occluderScene(scene::LightType::Point), 0.0009},         // measured 0.057%
        {occluderScene(scene::LightType::Spot), 0.007},           // 0.47%
        {occluderScene(scene::LightType::Directional), 0.00025},  // 0.015%
        {emptyScene(), 0.0001},                                   // 0.0051%
    };
    for (const auto& [s, bound] : cases) {
        render::Renderer renderer(context(), s);
        for (const render::Aov aov :
             {render::Aov::Scatter, render::Aov::Final, render::Aov::Transmittance}) {
            render::RenderSettings settings = smallSettings(render::Method::Reference, aov, 1);
            const FloatImage reference = renderer.render(settings).image;
            settings.method = render::Method::Incremental;
            settings.minmax.slices = 256;
            settings.minmax.columns = 256;
            settings.threads = 2;
            const render::FrameResult frame = renderer.render(settings);
            ASSERT_TRUE(frame.incremental.has_value());
            EXPECT_EQ(frame.incremental->pixels, size_t{settings.width} * settings.height);
            const double e = relativeL1(frame.image, reference);
            std::cout << s.source << " " << scene::toString(s.light.type) << " "
                      << render::toString(aov) << ": incremental vs reference " << e << "\n";
            EXPECT_LT(e, bound) << s.source << " " << scene::toString(s.light.type);
        }
    }
}

TEST_F(Render, ReferenceMatchesClosedFormWithoutOccluders) {
    // sigma_t -> 0, isotropic, no geometry: L = sigma_s I0 gamma_end / (4 pi D sin beta).
    scene::Scene s = emptyScene();
    s.medium = scene::Medium{{1e-9, 1e-9, 1e-9}, {0, 0, 0}, 0.0};
    render::Renderer renderer(context(), s);
    render::RenderSettings settings =
        smallSettings(render::Method::Reference, render::Aov::Scatter, 1);
    settings.referenceTolerance = 1e-8;
    const render::FrameResult frame = renderer.render(settings);
    const FloatImage& image = frame.image;
    ASSERT_TRUE(frame.referenceErrorEstimate.has_value());
    EXPECT_LT(*frame.referenceErrorEstimate, 1e-6) << "the bound must reflect the tolerance";
    const glm::dvec3 toLight = s.light.position - s.camera.position;
    const double distance = glm::length(toLight);
    const glm::dvec3 right = glm::normalize(glm::cross(s.camera.forward, s.camera.up));
    const double tanHalf = std::tan(s.camera.yfov / 2);
    const double aspect = double(settings.width) / settings.height;
    double worst = 0.0;
    for (uint32_t y = 0; y < settings.height; ++y) {
        for (uint32_t x = 0; x < settings.width; ++x) {
            const double nx = (x + 0.5) / settings.width * 2 - 1;
            const double ny = 1 - (y + 0.5) / settings.height * 2;
            const glm::dvec3 v = glm::normalize(s.camera.forward + nx * tanHalf * aspect * right +
                                                ny * tanHalf * s.camera.up);
            const double d = s.camera.zfar / glm::dot(v, s.camera.forward);
            const double beta = std::acos(glm::dot(v, toLight / distance));
            const double gammaEnd = std::atan2(d * std::sin(beta), distance - d * std::cos(beta));
            const double expected =
                1e-9 * s.light.intensity.x * gammaEnd / (4 * M_PI * distance * std::sin(beta));
            worst = std::max(worst, std::abs(image.at(x, y, 0) - expected) / expected);
        }
    }
    // float32 output: the comparison is as good as the image format allows.
    EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace vs::test
