// The min-max method on the GPU, on every shipped scene at the default settings: the scatter
// AOV within 2% relative L1 of the CPU reference on the same shadow map, and within 4% of the
// reference with exact geometry; the error falls as terms, slices and columns grow; the graph
// holds only the passes the scene needs; bound hits are counted.
// Measured at 128x96 (this machine, lavapipe): colonnade 0.59%, window_room 0.52%,
// projector 1.44%, canopy 1.42%, unshadowed 0.04% against the same-map reference.

#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "render/renderer.hpp"
#include "support/measured_bound.hpp"
#include "support/shipped_scenes.hpp"

namespace vs::test {
namespace {

render::RenderSettings scatterSettings(render::Method method, uint32_t w = 128, uint32_t h = 96) {
    render::RenderSettings s;
    s.width = w;
    s.height = h;
    s.method = method;
    s.aov = render::Aov::Scatter;
    return s;
}

double errorOf(const FloatImage& image, const FloatImage& reference) {
    EXPECT_EQ(countNonFinite(image), 0u) << "NaN or Inf in the image";
    return compareImages(image, reference).relativeL1;
}

class MinmaxScenes : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(MinmaxScenes, WithinTwoPercentOfTheReference) {
    const scene::Scene scene = shipped(GetParam());
    render::Renderer renderer(context(), scene);
    const render::FrameResult minmax = renderer.render(scatterSettings(render::Method::Minmax));
    const FloatImage reference = renderer.render(scatterSettings(render::Method::Reference)).image;
    render::RenderSettings exactSettings = scatterSettings(render::Method::Reference);
    exactSettings.referenceExact = true;
    const FloatImage exact = renderer.render(exactSettings).image;
    const double sameMap = errorOf(minmax.image, reference);
    const double geometric = errorOf(minmax.image, exact);
    std::cout << GetParam() << ": minmax vs reference " << sameMap << ", vs exact geometry "
              << geometric << "\n";
    EXPECT_LT(sameMap, 0.02);
    EXPECT_LT(geometric, 0.04);
    ASSERT_TRUE(minmax.minmax.has_value());
    EXPECT_EQ(minmax.minmax->pixels, size_t(128) * 96);
}

INSTANTIATE_TEST_SUITE_P(Shipped, MinmaxScenes,
                         ::testing::Values("colonnade.gltf", "window_room.gltf", "projector.gltf",
                                           "canopy.gltf", "unshadowed.gltf"),
                         [](const auto& p) {
                             return std::filesystem::path(p.param).stem().string();
                         });

class Minmax : public GpuTest {};

using minmax::MinmaxSettings;

/// A function of a settings edit: min-max's error at 96x72 with the edit, against the CPU
/// reference on the same map (and no NaN or Inf in the image).
auto minmaxErrorAt96x72(vk::Context& context, scene::Scene scene) {
    struct Probe {
        scene::Scene scene;
        std::unique_ptr<render::Renderer> renderer;
        FloatImage reference;
    };
    auto probe = std::make_shared<Probe>();
    probe->scene = std::move(scene);
    probe->renderer = std::make_unique<render::Renderer>(context, probe->scene);
    probe->reference =
        probe->renderer->render(scatterSettings(render::Method::Reference, 96, 72)).image;
    return [probe](const std::function<void(MinmaxSettings&)>& edit) {
        render::RenderSettings s = scatterSettings(render::Method::Minmax, 96, 72);
        edit(s.minmax);
        const FloatImage image = probe->renderer->render(s).image;
        EXPECT_EQ(countNonFinite(image), 0u);
        return errorOf(image, probe->reference);
    };
}

TEST_F(Minmax, ARendererSwitchesBackToRayMarching) {
    const scene::Scene scene = shipped("colonnade.gltf");
    render::Renderer renderer(context(), scene);
    render::RenderSettings s = scatterSettings(render::Method::Raymarch, 32, 24);
    const std::string before = renderer.describeGraph(s, false);
    (void)renderer.render(scatterSettings(render::Method::Minmax, 32, 24));
    const render::FrameResult after = renderer.render(s);
    EXPECT_EQ(after.graphText, before) << "a min-max frame left its passes behind";
    EXPECT_FALSE(after.minmax.has_value());
}

TEST_F(Minmax, ErrorFallsAsTermsSlicesAndColumnsGrow) {
    const scene::Scene scene = shipped("colonnade.gltf");
    render::Renderer renderer(context(), scene);
    const FloatImage reference =
        renderer.render(scatterSettings(render::Method::Reference, 96, 72)).image;
    auto error = [&](uint32_t terms, uint32_t slices, uint32_t columns) {
        render::RenderSettings s = scatterSettings(render::Method::Minmax, 96, 72);
        s.minmax.terms = terms;
        s.minmax.slices = slices;
        s.minmax.columns = columns;
        return errorOf(renderer.render(s).image, reference);
    };
    const double t1 = error(1, 1024, 1024), t2 = error(2, 1024, 1024), t4 = error(4, 1024, 1024);
    const double s64 = error(4, 64, 1024), s256 = error(4, 256, 1024), s1024 = t4;
    const double c64 = error(4, 1024, 64), c256 = error(4, 1024, 256), c1024 = t4;
    std::cout << "terms 1/2/4: " << t1 << " " << t2 << " " << t4 << "\nslices 64/256/1024: " << s64
              << " " << s256 << " " << s1024 << "\ncolumns 64/256/1024: " << c64 << " " << c256
              << " " << c1024 << "\n";
    EXPECT_GT(t1, t2);
    EXPECT_GT(t2, t4);
    EXPECT_GT(s64, s256);
    EXPECT_GT(s256, s1024);
    EXPECT_GT(c64, c256);
    EXPECT_GT(c256, c1024);
}

// Columns past the knee outerColumnRatio times wider (engine/minmax/README.md, "Columns") put
// the columns on the light rays that meet the scene: window_room's room is within 0.84 rad of
// a 3.1 rad range. Same column count, lower error.
TEST_F(Minmax, WiderColumnsPastTheKneeLowerAPointLightsError) {
    const auto error = minmaxErrorAt96x72(context(), shipped("window_room.gltf"));
    const double equal = error([](MinmaxSettings& m) { m.outerColumnRatio = 1.0; });
    const double wider = error([](MinmaxSettings& m) { m.outerColumnRatio = 8.0; });
    std::cout << "equal columns " << equal << ", wider past the knee " << wider << " (gain "
              << wider / equal << ")\n";
    EXPECT_LT(wider / equal, boundFromMeasured(0.68));
}

// A directional light's columns are offsets across its map, and its error falls with their
// width (engine/minmax/README.md, "Columns"): minmax.directionalColumns gives it more columns
// than a point or spot light, whose frames it leaves alone.
TEST_F(Minmax, DirectionalColumnsLowerADirectionalLightsErrorAndOnlyItsOwn) {
    const auto error = minmaxErrorAt96x72(context(), shipped("canopy.gltf"));
    const double same = error([](MinmaxSettings& m) { m.directionalColumns = 0; });
    const double more = error([](MinmaxSettings& m) { m.directionalColumns = 4095; });
    std::cout << "canopy: columns 1024 " << same << ", directional columns 4095 " << more
              << " (gain " << more / same << ")\n";
    EXPECT_LT(more / same, boundFromMeasured(0.294));

    const scene::Scene room = shipped("window_room.gltf");
    render::Renderer pointRenderer(context(), room);
    render::RenderSettings s = scatterSettings(render::Method::Minmax, 48, 36);
    const FloatImage point = pointRenderer.render(s).image;
    s.minmax.directionalColumns = 4095;
    EXPECT_EQ(errorOf(pointRenderer.render(s).image, point), 0.0)
        << "a point light's frame changed with the directional columns";
}

// Five to eight terms on grey tables are two lane groups, which the two-group variant of the
// walk sums (lit_runs.glsl): window_room's error falls with them as the SVD residual does, and
// both forms agree.
TEST_F(Minmax, EightTermsOnGreyTablesSumBothLaneGroups) {
    const scene::Scene scene = shipped("window_room.gltf");
    const auto error = minmaxErrorAt96x72(context(), scene);
    const double four = error([](MinmaxSettings& m) { m.terms = 4; });
    const double eight = error([](MinmaxSettings& m) { m.terms = 8; });
    std::cout << "window_room: 4 terms " << four << ", 8 terms " << eight << " (gain "
              << eight / four << ")\n";
    EXPECT_LT(eight / four, boundFromMeasured(0.722));

    render::Renderer renderer(context(), scene);
    render::RenderSettings s = scatterSettings(render::Method::Minmax, 48, 36);
    s.minmax.terms = 8;
    const FloatImage fragment = renderer.render(s).image;
    s.path = fg::PassForm::Compute;
    EXPECT_LT(errorOf(renderer.render(s).image, fragment), kRoundingFloor);
}

// terms 0 stops at the caller's cap (the balanced preset's 8), and a spot light's per-row sums
// lower it further: window_room's residual is above 1e-4 at every count, so it takes the cap;
// colonnade's grey per-row sums would hold 16, and a target of 1e-12 would want them, but the
// cap holds it at 8; projector's coloured per-row sums hold 4 at 1024 slices.
TEST_F(Minmax, AutomaticTermsStopAtTheCallersCapAndThePerRowSums) {
    const struct {
        const char* name;
        double target;
        uint32_t expected;
    } cases[] = {
        {"window_room.gltf", 1e-4, 8}, {"colonnade.gltf", 1e-12, 8}, {"projector.gltf", 1e-4, 4}};
    for (const auto& [name, target, expected] : cases) {
        SCOPED_TRACE(name);
        const scene::Scene scene = shipped(name);  // the renderer keeps a reference
        render::Renderer renderer(context(), scene);
        render::RenderSettings s = scatterSettings(render::Method::Minmax, 32, 24);
        s.minmax.terms = 0;
        s.minmax.errorTarget = target;
        s.minmax.automaticTermsCap = 8;
        const render::FrameResult frame = renderer.render(s);
        ASSERT_TRUE(frame.minmax.has_value());
        EXPECT_EQ(frame.minmax->terms, expected);
    }
}

// A medium whose sigma_t differs per channel needs one SVD per channel: the tables keep three
// kernels (gpu_tables.hpp), on the plain tables of a point light and on a spot light's per-row
// sums; no shipped scene has such a medium.
TEST_F(Minmax, AColouredMediumKeepsAKernelPerChannel) {
    for (const char* name : {"window_room.gltf", "colonnade.gltf"}) {
        SCOPED_TRACE(name);
        scene::Scene scene = shipped(name);
        scene.medium->sigmaA = glm::dvec3(0.0, 0.05, 0.15);
        render::Renderer renderer(context(), scene);
        const FloatImage reference =
            renderer.render(scatterSettings(render::Method::Reference, 64, 48)).image;
        const render::FrameResult minmax =
            renderer.render(scatterSettings(render::Method::Minmax, 64, 48));
        EXPECT_EQ(countNonFinite(minmax.image), 0u);
        // Per channel too: a wrong kernel in one channel is a third of the image's light.
        EXPECT_LT(errorOf(minmax.image, reference), 0.02);
    }
}

// --terms 0 on a textured spot light picks no more terms than its per-row sums can hold
// (1024 slices x 3 coloured channels: one lane group of four terms), where it used to fail.
TEST_F(Minmax, AutomaticTermsFitTheSpotLightsTables) {
    const scene::Scene scene = shipped("projector.gltf");
    render::Renderer renderer(context(), scene);
    render::RenderSettings s = scatterSettings(render::Method::Minmax, 32, 24);
    s.minmax.terms = 0;
    s.minmax.errorTarget = 1e-12;  // more than any cap allows
    const render::FrameResult frame = renderer.render(s);
    ASSERT_TRUE(frame.minmax.has_value());
    EXPECT_EQ(frame.minmax->terms, 4u);
    EXPECT_EQ(countNonFinite(frame.image), 0u);
    s.minmax.slices = 512;  // 512 x 3 x 2 groups: room for 8
    EXPECT_EQ(renderer.render(s).minmax->terms, 8u);
}

TEST_F(Minmax, BoundHitsAreFinishedAndCounted) {
    const scene::Scene scene = shipped("colonnade.gltf");
    render::Renderer renderer(context(), scene);
    render::RenderSettings s = scatterSettings(render::Method::Minmax, 96, 72);
    const render::FrameResult free = renderer.render(s);
    s.minmax.maxIterations = 4;
    s.minmax.fallbackSteps = 4096;  // one column per step: the march is exact
    const render::FrameResult bounded = renderer.render(s);
    ASSERT_TRUE(free.minmax && bounded.minmax);
    EXPECT_EQ(free.minmax->boundHits, 0u);
    EXPECT_GT(bounded.minmax->boundHits, bounded.minmax->pixels / 4);
    // Finished correctly: with one-column fallback steps the march sees what the walk would.
    EXPECT_LT(compareImages(bounded.image, free.image).relativeL1, 1e-4);
}

// The switch to ray marching near the epipole must not leave a seam: the traversed pixels
// next to the marched disc are no worse than the rest of the image.
TEST_F(Minmax, NoSeamAtTheEpipoleSwitch) {
    const scene::Scene scene = shipped("window_room.gltf");  // the light through the window
    render::Renderer renderer(context(), scene);
    render::RenderSettings s = scatterSettings(render::Method::Minmax, 128, 96);
    s.minmax.epipoleAngle = 0.08;  // a disc wide enough to have a ring around it
    const render::FrameResult minmax = renderer.render(s);
    const FloatImage reference =
        renderer.render(scatterSettings(render::Method::Reference, 128, 96)).image;
    ASSERT_TRUE(minmax.minmax);
    const std::vector<uint8_t>& status = minmax.minmax->status;
    ASSERT_GT(minmax.minmax->marchedPixels, 20u);
    std::vector<uint8_t> ring(status.size(), 0), rest(status.size(), 0), marched(status.size(), 0);
    constexpr int kRing = 3;
    for (int y = 0; y < 96; ++y) {
        for (int x = 0; x < 128; ++x) {
            const size_t i = size_t(y) * 128 + x;
            marched[i] = status[i] == 0;
            if (status[i] == 0) {
                continue;
            }
            bool nearDisc = false;
            for (int dy = -kRing; dy <= kRing; ++dy) {
                for (int dx = -kRing; dx <= kRing; ++dx) {
                    const int xx = x + dx, yy = y + dy;
                    nearDisc |= xx >= 0 && yy >= 0 && xx < 128 && yy < 96 &&
                                status[size_t(yy) * 128 + xx] == 0;
                }
            }
            (nearDisc ? ring : rest)[i] = 1;
        }
    }
    const double ringError = compareImages(minmax.image, reference, ring).relativeL1;
    const double restError = compareImages(minmax.image, reference, rest).relativeL1;
    const double discError = compareImages(minmax.image, reference, marched).relativeL1;
    std::cout << "epipole switch: marched disc " << discError << ", ring " << ringError << ", rest "
              << restError << "\n";
    // Measured at 128x96: disc 0.147%, ring 0.151%, rest 0.747% (shadow edges of the window).
    EXPECT_LT(discError, boundFromMeasured(0.00147)) << "the march near the light";
    EXPECT_LT(ringError, boundFromMeasured(0.00151)) << "the min-max pixels next to the switch";
    EXPECT_LT(restError, boundFromMeasured(0.00748)) << "the min-max pixels away from the switch";
    // No step across the switch: the ring is no worse than its neighbourhood on either side,
    // the marched disc and the rest of the image.
    EXPECT_LT(ringError, kMeasuredHeadroom * discError) << "a step in error across the switch";
    EXPECT_LT(ringError, restError) << "the pixels next to the switch worse than the rest";
}

// Epipolar sampling (minmax/ray_samples.hpp): a walk at samples every 4 pixels along each
// slice, interpolated where a pixel's surface lies on its samples' line and its end's light
// matches theirs, else the pixel's own walk. The error it adds to the walk's stays at what it
// measured on the point and directional lights (window_room 0.331% -> 0.378%, canopy 1.354%
// -> 1.410%); without the end's light test it added 2.9x and 2.6x that. At 96x72 the samples
// are farthest apart in the scene's terms: at 512x512 it adds less (docs/results.md).
TEST_F(Minmax, EpipolarSamplingAddsLittleToThePerPixelWalksError) {
    const struct {
        const char* name;
        double measuredExcess;
    } cases[] = {{"window_room.gltf", 4.78e-4}, {"canopy.gltf", 5.62e-4}};
    for (const auto& [name, measuredExcess] : cases) {
        SCOPED_TRACE(name);
        const auto error = minmaxErrorAt96x72(context(), shipped(name));
        const double walked = error([](MinmaxSettings& m) { m.sampleSpacing = 0.0; });
        const double sampled = error([](MinmaxSettings& m) { m.sampleSpacing = 4.0; });
        std::cout << name << ": a walk per pixel " << walked << ", sampled every 4 pixels "
                  << sampled << " (adds " << sampled - walked << ")\n";
        EXPECT_LT(sampled - walked, boundFromMeasured(measuredExcess));
    }
}

// The compute form walks the pixels the samples do not serve after sorting them to the
// group's first invocations; the fragment form marks them in a pixel mask and walks them in
// the next pass, under its depth test: the same image.
TEST_F(Minmax, EpipolarSamplingFormsAgree) {
    for (const char* name : {"window_room.gltf", "canopy.gltf"}) {
        SCOPED_TRACE(name);
        const scene::Scene scene = shipped(name);
        render::Renderer renderer(context(), scene);
        render::RenderSettings s = scatterSettings(render::Method::Minmax, 64, 48);
        s.minmax.sampleSpacing = 4.0;
        const render::FrameResult fragment = renderer.render(s);
        s.path = fg::PassForm::Compute;
        const render::FrameResult compute = renderer.render(s);
        EXPECT_NE(fragment.graphText.find("\"minmax ray samples\" fragment"), std::string::npos)
            << fragment.graphText;
        EXPECT_NE(fragment.graphText.find("\"minmax edge walks\" fragment"), std::string::npos)
            << fragment.graphText;
        EXPECT_NE(compute.graphText.find("\"minmax ray samples\" compute"), std::string::npos)
            << compute.graphText;
        EXPECT_LT(errorOf(compute.image, fragment.image), kRoundingFloor);
    }
}

std::string graphOf(const char* sceneName) {
    const scene::Scene scene = shipped(sceneName);
    render::Renderer renderer(gpuContext(), scene);
    render::RenderSettings s = scatterSettings(render::Method::Minmax);
    s.aov = render::Aov::Final;
    return renderer.describeGraph(s, false);
}

bool runs(const std::string& graph, const std::string& pass) {
    return graph.find("\"" + pass + "\" fragment") != std::string::npos;
}

TEST_F(Minmax, GraphHoldsOnlyThePassesEachSceneNeeds) {
    const std::string colonnade = graphOf("colonnade.gltf");  // spot, epipole off screen
    EXPECT_TRUE(runs(colonnade, "rectify") && runs(colonnade, "minmax level 2") &&
                runs(colonnade, "prefix init") && runs(colonnade, "minmax scatter"))
        << colonnade;
    EXPECT_FALSE(runs(colonnade, "epipole march")) << colonnade;
    EXPECT_FALSE(runs(colonnade, "raymarch"));

    const std::string room = graphOf("window_room.gltf");  // point light, epipole on screen
    EXPECT_TRUE(runs(room, "epipole march")) << room;
    EXPECT_TRUE(runs(room, "shadow-map +x"));
    EXPECT_FALSE(runs(room, "prefix init")) << "an untextured point light needs no T sums";

    const std::string canopy = graphOf("canopy.gltf");  // directional: closed-form runs
    EXPECT_EQ(canopy.find("svd-B"), std::string::npos) << canopy;
    EXPECT_FALSE(runs(canopy, "prefix init"));

    const std::string empty = graphOf("unshadowed.gltf");  // no geometry
    EXPECT_FALSE(runs(empty, "shadow-map +x")) << empty;
    // The library's default walks every pixel: no samples.
    EXPECT_FALSE(runs(colonnade, "minmax ray samples")) << colonnade;
}

}  // namespace
}  // namespace vs::test
