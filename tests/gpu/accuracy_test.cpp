// Accuracy of the references on every shipped scene, against exact geometry, at 64x48 (scatter
// AOV): the CPU reference with the GPU's 2048 shadow map and the 4096-step ray march must each
// stay within its own measured relative L1 against the CPU reference with exact ray-triangle
// visibility, with the headroom of boundFromMeasured(). Both must also meet the accuracy the
// project claims for them: 3% where a shadow map is involved, 1% on the unshadowed scene.

#include <filesystem>
#include <iostream>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "render/renderer.hpp"
#include "scene/gltf_loader.hpp"
#include "support/measured_bound.hpp"

namespace vs::test {
namespace {

struct AccuracyCase {
    const char* scene;  ///< file under scenes/
    /// Relative L1 against exact geometry at 64x48, measured on lavapipe.
    double referenceError;  ///< the CPU reference on the 2048 map
    double raymarchError;   ///< the 4096-step ray march
};

void PrintTo(const AccuracyCase& c, std::ostream* os) {
    *os << c.scene;
}

// Measured at 64x48 (lavapipe, this machine). The margins to the claims, bound / claim: colonnade
// 0.17% / 3%, window_room 0.81% / 3%, projector 0.007% and 0.32% / 3%, canopy 1.4% / 3% (the
// tightest: 4 cm map texels under 30 m rays), unshadowed 2e-5 / 1% (no shadow map: the CPU
// reference is the exact one, and the ray march differs by float rounding).
const AccuracyCase kCases[] = {
    {"colonnade.gltf", 1.32e-3, 1.44e-3}, {"window_room.gltf", 6.45e-3, 6.44e-3},
    {"projector.gltf", 3.9e-5, 2.59e-3},  {"canopy.gltf", 1.106e-2, 1.116e-2},
    {"unshadowed.gltf", 0.0, 3.2e-6},
};

class Accuracy : public GpuTest, public ::testing::WithParamInterface<AccuracyCase> {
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
    const AccuracyCase& c = GetParam();
    const scene::Scene scene = scene::loadScene(
        std::filesystem::path(VOLSHADOW_TEST_DIR).parent_path() / "scenes" / c.scene);
    render::Renderer renderer(context(), scene);
    const FloatImage exact = render(renderer, render::Method::Reference, true);
    const FloatImage reference = render(renderer, render::Method::Reference, false);
    const FloatImage raymarch = render(renderer, render::Method::Raymarch, false);
    const double referenceError = compareImages(reference, exact).relativeL1;
    const double raymarchError = compareImages(raymarch, exact).relativeL1;
    std::cout << c.scene << " against exact geometry at 64x48: CPU reference (2048 map) "
              << referenceError << ", 4096-step ray march " << raymarchError << "\n";
    EXPECT_LT(referenceError, boundFromMeasured(c.referenceError)) << "CPU reference, 2048 map";
    EXPECT_LT(raymarchError, boundFromMeasured(c.raymarchError)) << "4096-step ray march";
    const double claimed = scene.hasGeometry() ? 0.03 : 0.01;
    EXPECT_LT(boundFromMeasured(c.referenceError), claimed) << "the claim holds with the headroom";
    EXPECT_LT(boundFromMeasured(c.raymarchError), claimed) << "the claim holds with the headroom";
}

INSTANTIATE_TEST_SUITE_P(Scenes, Accuracy, ::testing::ValuesIn(kCases), [](const auto& p) {
    return std::filesystem::path(p.param.scene).stem().string();
});

}  // namespace
}  // namespace vs::test
