// The geometry passes' draw forms (engine/passes/geometry_settings.hpp): the camera pass drawn
// one material at a time (the default), and after a depth pre-pass, gives the image it gives
// drawn one glTF primitive at a time, as it did before the batching; the bare depth-only passes
// the benchmark adds (RenderSettings::depthOnlyPasses) run and change nothing.
// Measured on lavapipe at 128x96, final AOV, 16-step ray march (relative L1 / largest
// difference against per node): per material 0 / 0 and after the pre-pass 0 / 0 on the house
// (volshadow-scenegen --house: 275 nodes, 21 materials), the window room (a cube map) and the
// projector (the textured variant). Identical, not close: the house's nodes of one material
// do not overlap one another at equal depth, the per-node draws of a material are concatenated
// in their order, and the pre-pass's depths equal the camera pass's (both vertex shaders
// declare gl_Position invariant), so every pixel shades the same surface. Bounds:
// boundFromMeasured of those zeros (support/measured_bound.hpp).

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "render/renderer.hpp"
#include "scene/gltf_loader.hpp"
#include "support/frame_passes.hpp"
#include "support/measured_bound.hpp"
#include "support/shipped_scenes.hpp"

namespace vs::test {
namespace {

Frame renderFrame(render::Renderer& renderer, passes::GeometrySettings geometry,
                  bool depthOnlyPasses = false) {
    render::RenderSettings s;
    s.width = 128;
    s.height = 96;
    s.method = render::Method::Raymarch;
    s.steps = 16;
    s.shadowSize = 512;
    s.geometry = geometry;
    s.depthOnlyPasses = depthOnlyPasses;
    return frameOf(renderer.render(s));
}

void expectSameImage(const Frame& frame, const Frame& baseline, const char* what) {
    EXPECT_EQ(countNonFinite(frame.image), 0u) << what;
    const ImageDiff diff = compareImages(frame.image, baseline.image);
    std::cout << what << ": relative L1 " << diff.relativeL1 << ", max " << diff.maxAbs << "\n";
    EXPECT_LE(diff.relativeL1, boundFromMeasured(0.0)) << what;
    EXPECT_LE(diff.maxAbs, boundFromMeasured(0.0)) << what;
}

scene::Scene house() {
    return scene::loadScene(std::filesystem::path(VOLSHADOW_HOUSE_SCENE));
}

struct SceneCase {
    const char* name;
    scene::Scene (*load)();
};

void PrintTo(const SceneCase& c, std::ostream* os) {
    *os << c.name;
}

class GeometryPasses : public GpuTest, public ::testing::WithParamInterface<SceneCase> {};

TEST_P(GeometryPasses, BatchedAndPrepassedCameraPassesGiveThePerNodeImage) {
    const scene::Scene s = GetParam().load();
    ASSERT_TRUE(s.medium);
    render::Renderer renderer(context(), s);
    const Frame perNode =
        renderFrame(renderer, {.batching = passes::DrawBatching::PerNode, .depthPrepass = false});
    ASSERT_EQ(countNonFinite(perNode.image), 0u);
    const Frame perMaterial = renderFrame(
        renderer, {.batching = passes::DrawBatching::PerMaterial, .depthPrepass = false});
    const Frame prepass = renderFrame(
        renderer, {.batching = passes::DrawBatching::PerMaterial, .depthPrepass = true});
    EXPECT_FALSE(hasPass(perMaterial, "camera depth"));
    EXPECT_TRUE(hasPass(prepass, "camera depth"));
    expectSameImage(perMaterial, perNode, "per material vs per node");
    expectSameImage(prepass, perNode, "after the depth pre-pass vs per node");
}

TEST_P(GeometryPasses, DepthOnlyPassesRunAndChangeNothing) {
    const scene::Scene s = GetParam().load();
    render::Renderer renderer(context(), s);
    const Frame plain = renderFrame(renderer, {});
    const Frame probed = renderFrame(renderer, {}, true);
    EXPECT_FALSE(hasPass(plain, "depth-only"));
    EXPECT_TRUE(hasPass(probed, "depth-only camera"));
    EXPECT_TRUE(hasPass(probed, "depth-only light"));
    expectSameImage(probed, plain, "with the depth-only passes vs without");
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, GeometryPasses,
    ::testing::Values(SceneCase{"house", house},
                      SceneCase{"window_room", [] { return shipped("window_room.gltf"); }},
                      SceneCase{"projector", [] { return shipped("projector.gltf"); }}),
    [](const ::testing::TestParamInfo<SceneCase>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace vs::test
