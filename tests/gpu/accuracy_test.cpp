// Accuracy of the references on every shipped scene, against exact geometry: the CPU
// reference with the GPU's 2048 shadow map and 4096-step ray marching must both stay within
// 3% relative L1 (scatter AOV) of the CPU reference with exact ray-triangle visibility; on
// the unshadowed scene the ray march must be within 1% of the CPU reference.
// Measured (128x96, this machine): colonnade 0.13% / 0.14%, window_room 0.57% / 0.57%,
// projector 0.004% / 0.30%, canopy 1.09% / 1.10%; unshadowed ray march 1.5e-6.

#include <filesystem>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "render/renderer.hpp"
#include "scene/gltf_loader.hpp"

namespace vs::test {
namespace {

class Accuracy : public GpuTest, public ::testing::WithParamInterface<const char*> {
protected:
    FloatImage render(render::Renderer& renderer, render::Method method, bool exact) {
        render::RenderSettings s;
        s.width = 64;
        s.height = 48;
        s.method = method;
        s.aov = render::Aov::Scatter;
        s.steps = 4096;
        s.shadowSize = 2048;
        s.referenceExact = exact;
        FloatImage image = renderer.render(s).image;
        EXPECT_EQ(countNonFinite(image), 0u);
        return image;
    }
};

TEST_P(Accuracy, ShadowMapMethodsAgreeWithExactGeometry) {
    const scene::Scene scene = scene::loadScene(
        std::filesystem::path(VOLSHADOW_TEST_DIR).parent_path() / "scenes" / GetParam());
    render::Renderer renderer(context(), scene);
    const FloatImage exact = render(renderer, render::Method::Reference, true);
    const FloatImage reference = render(renderer, render::Method::Reference, false);
    const FloatImage raymarch = render(renderer, render::Method::Raymarch, false);
    const double bound = scene.hasGeometry() ? 0.03 : 0.01;
    EXPECT_LT(compareImages(reference, exact).relativeL1, bound) << "CPU reference, 2048 map";
    EXPECT_LT(compareImages(raymarch, exact).relativeL1, bound) << "4096-step ray march";
}

INSTANTIATE_TEST_SUITE_P(Scenes, Accuracy,
                         ::testing::Values("colonnade.gltf", "window_room.gltf", "projector.gltf",
                                           "canopy.gltf", "unshadowed.gltf"),
                         [](const auto& p) {
                             return std::filesystem::path(p.param).stem().string();
                         });

}  // namespace
}  // namespace vs::test
