// Simulate only the effects a scene calls for (docs/architecture.md): for each rule of the
// effect detection (engine/effect/effect_detection.hpp), a scene built for it renders with
// only the passes the rule leaves, and its image equals the full graph's
// (RenderSettings::cullEffects false, "--no-effect-culling") within a bound measured here.
// Measured on lavapipe at 96x72 (relative L1 / largest difference, scatter AOV):
//   unshadowed, min-max: point 0 / 0, spot 4.6e-8 / 7.5e-8, directional 0 / 0, no geometry
//     (point) 0 / 0: the walk over a tree that is lit everywhere finds the same one run from
//     the same tables, and the same march near the epipole; the spot light's run ends
//     between its per-row sums' coarse texels, in another order of float additions;
//   unshadowed, ray march: 0 / 0 (the same march, without shadow-map lookups that find
//     nothing);
//   sigma_s = 0, final AOV: 0 / 0 (the scattering pass added zeros);
//   epipole off screen: 0 / 0 (the march discarded every pixel).
// Each bound is boundFromMeasured (support/measured_bound.hpp) of those values.

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "render/renderer.hpp"
#include "support/frame_passes.hpp"
#include "support/measured_bound.hpp"
#include "support/shipped_scenes.hpp"
#include "support/test_scenes.hpp"

namespace vs::test {
namespace {

Frame renderFrame(render::Renderer& renderer, render::Method method, render::Aov aov, bool cull) {
    render::RenderSettings s;
    s.width = 96;
    s.height = 72;
    s.method = method;
    s.aov = aov;
    s.cullEffects = cull;
    return frameOf(renderer.render(s));
}

std::string list(const Frame& frame) {
    std::string out;
    for (const std::string& name : frame.passes) {
        out += " [" + name + "]";
    }
    return out;
}

// The culled frame against the full one: no NaN or Inf, within the bounds.
void expectSameImage(const Frame& culled, const Frame& full, double l1Bound, double maxBound) {
    EXPECT_EQ(countNonFinite(culled.image), 0u);
    EXPECT_EQ(countNonFinite(full.image), 0u);
    const ImageDiff diff = compareImages(culled.image, full.image);
    std::cout << "culled vs full: relative L1 " << diff.relativeL1 << ", max " << diff.maxAbs
              << "\n";
    EXPECT_LE(diff.relativeL1, l1Bound);
    EXPECT_LE(diff.maxAbs, maxBound);
}

class EffectCulling : public GpuTest {};

struct UnshadowedCase {
    scene::LightType light;
    double l1;   ///< measured relative L1, culled vs full
    double max;  ///< measured largest difference
};

void PrintTo(const UnshadowedCase& c, std::ostream* os) {
    *os << toString(c.light);
}

class UnshadowedMinmax : public GpuTest, public ::testing::WithParamInterface<UnshadowedCase> {};

TEST_P(UnshadowedMinmax, OnePassGivesTheWalksImage) {
    const scene::Scene scene = overOccluderScene(GetParam().light);
    render::Renderer renderer(context(), scene);
    const Frame culled = renderFrame(renderer, render::Method::Minmax, render::Aov::Scatter, true);
    const Frame full = renderFrame(renderer, render::Method::Minmax, render::Aov::Scatter, false);
    EXPECT_TRUE(hasPass(culled, "minmax unshadowed scatter")) << list(culled);
    for (const char* gone :
         {"shadow-map", "minmax level", "minmax merge", "minmax scatter", "epipole march"}) {
        EXPECT_FALSE(hasPass(culled, gone)) << gone << ":" << list(culled);
    }
    // A spot light keeps the rectification of its falloff T and T's per-row sums.
    const bool spot = GetParam().light == scene::LightType::Spot;
    EXPECT_EQ(hasPass(culled, "rectify"), spot) << list(culled);
    EXPECT_EQ(hasPass(culled, "prefix init"), spot) << list(culled);
    EXPECT_TRUE(hasPass(full, "shadow-map") && hasPass(full, "minmax level 2") &&
                hasPass(full, "minmax scatter") && hasPass(full, "epipole march"))
        << list(full);
    expectSameImage(culled, full, boundFromMeasured(GetParam().l1),
                    boundFromMeasured(GetParam().max));
}

INSTANTIATE_TEST_SUITE_P(Lights, UnshadowedMinmax,
                         ::testing::Values(UnshadowedCase{scene::LightType::Point, 0.0, 0.0},
                                           UnshadowedCase{scene::LightType::Spot, 4.7e-8, 7.5e-8},
                                           UnshadowedCase{scene::LightType::Directional, 0.0, 0.0}),
                         [](const auto& p) { return std::string(toString(p.param.light)); });

TEST_F(EffectCulling, WithoutGeometryMinmaxIsOnePass) {
    const scene::Scene scene = emptyScene();
    render::Renderer renderer(context(), scene);
    const Frame culled = renderFrame(renderer, render::Method::Minmax, render::Aov::Scatter, true);
    const Frame full = renderFrame(renderer, render::Method::Minmax, render::Aov::Scatter, false);
    // Besides the camera's surface distances and the tables' upload: the one pass.
    std::vector<std::string> volumetric = culled.passes;
    std::erase(volumetric, std::string("camera"));
    std::erase(volumetric, std::string("upload svd tables"));
    EXPECT_EQ(volumetric, std::vector<std::string>{"minmax unshadowed scatter"}) << list(culled);
    EXPECT_TRUE(hasPass(full, "rectify") && hasPass(full, "minmax level 2")) << list(full);
    expectSameImage(culled, full, boundFromMeasured(0.0), boundFromMeasured(0.0));
}

TEST_F(EffectCulling, UnshadowedRayMarchDrawsNoShadowMap) {
    const scene::Scene scene = overOccluderScene(scene::LightType::Spot);
    render::Renderer renderer(context(), scene);
    const Frame culled =
        renderFrame(renderer, render::Method::Raymarch, render::Aov::Scatter, true);
    const Frame full = renderFrame(renderer, render::Method::Raymarch, render::Aov::Scatter, false);
    EXPECT_FALSE(hasPass(culled, "shadow-map")) << list(culled);
    EXPECT_TRUE(hasPass(culled, "raymarch")) << list(culled);
    EXPECT_TRUE(hasPass(full, "shadow-map")) << list(full);
    expectSameImage(culled, full, boundFromMeasured(0.0), boundFromMeasured(0.0));
}

TEST_F(EffectCulling, AMediumThatOnlyAbsorbsHasNoScatteringPass) {
    scene::Scene scene = shipped("colonnade.gltf");
    scene.medium->sigmaA += scene.medium->sigmaS;
    scene.medium->sigmaS = glm::dvec3(0.0);
    render::Renderer renderer(context(), scene);
    for (render::Method method : {render::Method::Minmax, render::Method::Raymarch}) {
        const Frame culled = renderFrame(renderer, method, render::Aov::Final, true);
        const Frame full = renderFrame(renderer, method, render::Aov::Final, false);
        for (const char* gone : {"rectify", "minmax", "raymarch", "upload svd tables"}) {
            EXPECT_FALSE(hasPass(culled, gone)) << gone << ":" << list(culled);
        }
        // The surfaces keep their shadows and the transmittance.
        EXPECT_TRUE(hasPass(culled, "shadow-map") && hasPass(culled, "camera") &&
                    hasPass(culled, "composite"))
            << list(culled);
        EXPECT_TRUE(hasPass(full, method == render::Method::Minmax ? "minmax scatter" : "raymarch"))
            << list(full);
        expectSameImage(culled, full, boundFromMeasured(0.0), boundFromMeasured(0.0));
        // The scatter AOV is black without a pass.
        const Frame scatter = renderFrame(renderer, method, render::Aov::Scatter, true);
        EXPECT_TRUE(scatter.passes.empty()) << list(scatter);
        EXPECT_EQ(
            compareImages(scatter.image, FloatImage::make(96, 72, {"R", "G", "B"}, 0.0f)).maxAbs,
            0.0);
    }
}

TEST_F(EffectCulling, WithoutAMediumNoVolumetricPass) {
    scene::Scene scene = shipped("colonnade.gltf");
    scene.medium.reset();
    render::Renderer renderer(context(), scene);
    const Frame culled = renderFrame(renderer, render::Method::Minmax, render::Aov::Final, true);
    const Frame full = renderFrame(renderer, render::Method::Minmax, render::Aov::Final, false);
    EXPECT_EQ(culled.passes, full.passes) << "no medium: the same graph either way";
    for (const char* gone : {"rectify", "minmax", "raymarch", "epipole march"}) {
        EXPECT_FALSE(hasPass(culled, gone)) << gone << ":" << list(culled);
    }
    expectSameImage(culled, full, boundFromMeasured(0.0), boundFromMeasured(0.0));
}

TEST_F(EffectCulling, TheEpipoleOffScreenNeedsNoMarch) {
    const scene::Scene scene = shipped("colonnade.gltf");  // the light behind the view
    render::Renderer renderer(context(), scene);
    const Frame culled = renderFrame(renderer, render::Method::Minmax, render::Aov::Scatter, true);
    const Frame full = renderFrame(renderer, render::Method::Minmax, render::Aov::Scatter, false);
    EXPECT_FALSE(hasPass(culled, "epipole march")) << list(culled);
    EXPECT_TRUE(hasPass(full, "epipole march")) << list(full);
    EXPECT_TRUE(hasPass(culled, "minmax scatter") && hasPass(culled, "shadow-map")) << list(culled);
    expectSameImage(culled, full, boundFromMeasured(0.0), boundFromMeasured(0.0));
}

TEST_F(EffectCulling, LightsWithoutTextureOrConeNeedNoTSums) {
    // A point light: no light factor T, so no rectified T and no per-row sums; a directional
    // light: closed-form runs, no SVD tables at all. Neither has a full graph that differs:
    // the passes never exist for them.
    for (const char* name : {"window_room.gltf", "canopy.gltf"}) {
        const scene::Scene scene = shipped(name);
        render::Renderer renderer(context(), scene);
        const Frame frame =
            renderFrame(renderer, render::Method::Minmax, render::Aov::Scatter, true);
        const Frame full =
            renderFrame(renderer, render::Method::Minmax, render::Aov::Scatter, false);
        EXPECT_TRUE(hasPass(frame, "rectify") && hasPass(frame, "minmax scatter")) << list(frame);
        EXPECT_FALSE(hasPass(frame, "prefix")) << name << ":" << list(frame);
        if (scene.light.type == scene::LightType::Directional) {
            EXPECT_FALSE(hasPass(frame, "upload svd tables")) << list(frame);
        }
        // Apart from the epipole march and its mask (their own rule) and the tables' upload
        // (the first frame of the renderer's slot only), the same passes.
        const auto sameRule = [](std::vector<std::string> passes) {
            std::erase(passes, std::string("epipole march"));
            std::erase(passes, std::string("epipole mask"));
            std::erase(passes, std::string("upload svd tables"));
            return passes;
        };
        EXPECT_EQ(sameRule(frame.passes), sameRule(full.passes)) << name;
    }
}

}  // namespace
}  // namespace vs::test
