// Image tests: every shipped scene rendered on lavapipe and compared with a stored reference
// image (tests/image/references/*.exr).
//
// Metric: relative L1 = sum |a - r| / sum |r| over all channels of the AOV, and any NaN or
// Inf in the new image fails the test. A failing case writes the new image and |a - r| into
// build/tests/image-output/ (EXR and PNG) so a developer can look at them.
//
// Re-bless after an intended change:  VOLSHADOW_BLESS=1 ctest --test-dir build -L image
// (then look at the new references before committing them).

#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "image/image_io.hpp"
#include "render/renderer.hpp"
#include "scene/gltf_loader.hpp"

namespace vs::test {
namespace {

struct ImageCase {
    const char* scene;  ///< file under scenes/
    render::Method method;
    render::Aov aov;
    fg::PassForm path;
    uint32_t width;
    uint32_t height;
    /// Relative-L1 bound against the stored reference. The GPU methods are deterministic on
    /// one lavapipe build; the bound leaves room for another LLVM's float contraction, far
    /// below what a real regression (a moved shadow, a wrong phase) changes (> 1e-2).
    double bound;
};

std::string caseName(const ImageCase& c) {
    return fmt::format("{}_{}_{}_{}", std::filesystem::path(c.scene).stem().string(),
                       render::toString(c.method), render::toString(c.aov),
                       c.path == fg::PassForm::Compute ? "compute" : "fragment");
}

constexpr double kGpuBound = 2e-3;
// The CPU reference is double precision and deterministic; only the GPU-rendered shadow map
// and surface distances it reads could move.
constexpr double kReferenceBound = 2e-3;

const ImageCase kCases[] = {
    {"colonnade.gltf", render::Method::Raymarch, render::Aov::Final, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"colonnade.gltf", render::Method::Raymarch, render::Aov::Scatter, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"colonnade.gltf", render::Method::Raymarch, render::Aov::Scatter, fg::PassForm::Compute, 256,
     192, kGpuBound},
    {"colonnade.gltf", render::Method::Reference, render::Aov::Scatter, fg::PassForm::Fragment, 128,
     96, kReferenceBound},
    {"window_room.gltf", render::Method::Raymarch, render::Aov::Final, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"window_room.gltf", render::Method::Raymarch, render::Aov::Scatter, fg::PassForm::Fragment,
     256, 192, kGpuBound},
    {"window_room.gltf", render::Method::Raymarch, render::Aov::Scatter, fg::PassForm::Compute, 256,
     192, kGpuBound},
    {"window_room.gltf", render::Method::Reference, render::Aov::Scatter, fg::PassForm::Fragment,
     128, 96, kReferenceBound},
    {"projector.gltf", render::Method::Raymarch, render::Aov::Final, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"projector.gltf", render::Method::Raymarch, render::Aov::Scatter, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"projector.gltf", render::Method::Raymarch, render::Aov::Scatter, fg::PassForm::Compute, 256,
     192, kGpuBound},
    {"projector.gltf", render::Method::Reference, render::Aov::Scatter, fg::PassForm::Fragment, 128,
     96, kReferenceBound},
    {"canopy.gltf", render::Method::Raymarch, render::Aov::Final, fg::PassForm::Fragment, 256, 192,
     kGpuBound},
    {"canopy.gltf", render::Method::Raymarch, render::Aov::Scatter, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"canopy.gltf", render::Method::Raymarch, render::Aov::Scatter, fg::PassForm::Compute, 256, 192,
     kGpuBound},
    {"canopy.gltf", render::Method::Reference, render::Aov::Scatter, fg::PassForm::Fragment, 128,
     96, kReferenceBound},
    {"unshadowed.gltf", render::Method::Raymarch, render::Aov::Scatter, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"unshadowed.gltf", render::Method::Raymarch, render::Aov::Final, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"unshadowed.gltf", render::Method::Raymarch, render::Aov::Scatter, fg::PassForm::Compute, 256,
     192, kGpuBound},
    {"unshadowed.gltf", render::Method::Reference, render::Aov::Scatter, fg::PassForm::Fragment,
     128, 96, kReferenceBound},
    {"colonnade.gltf", render::Method::Minmax, render::Aov::Scatter, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"colonnade.gltf", render::Method::Minmax, render::Aov::Final, fg::PassForm::Fragment, 256, 192,
     kGpuBound},
    {"window_room.gltf", render::Method::Minmax, render::Aov::Scatter, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"window_room.gltf", render::Method::Minmax, render::Aov::Final, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"projector.gltf", render::Method::Minmax, render::Aov::Scatter, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"projector.gltf", render::Method::Minmax, render::Aov::Final, fg::PassForm::Fragment, 256, 192,
     kGpuBound},
    {"canopy.gltf", render::Method::Minmax, render::Aov::Scatter, fg::PassForm::Fragment, 256, 192,
     kGpuBound},
    {"canopy.gltf", render::Method::Minmax, render::Aov::Final, fg::PassForm::Fragment, 256, 192,
     kGpuBound},
    {"unshadowed.gltf", render::Method::Minmax, render::Aov::Scatter, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"unshadowed.gltf", render::Method::Minmax, render::Aov::Final, fg::PassForm::Fragment, 256,
     192, kGpuBound},
    {"unshadowed.gltf", render::Method::Reference, render::Aov::Transmittance,
     fg::PassForm::Fragment, 128, 96, kReferenceBound},
};

class ImageTest : public GpuTest, public ::testing::WithParamInterface<ImageCase> {};

TEST_P(ImageTest, MatchesStoredReference) {
    const ImageCase& c = GetParam();
    const std::filesystem::path root = VOLSHADOW_TEST_DIR;
    const scene::Scene scene = scene::loadScene(root.parent_path() / "scenes" / c.scene);
    render::RenderSettings settings;
    settings.width = c.width;
    settings.height = c.height;
    settings.method = c.method;
    settings.aov = c.aov;
    settings.path = c.path;
    settings.steps = 256;
    settings.shadowSize = 512;
    render::Renderer renderer(context(), scene);
    const FloatImage image = renderer.render(settings).image;
    ASSERT_EQ(countNonFinite(image), 0u) << "NaN or Inf in the rendered image";

    const std::string name = caseName(c);
    const std::filesystem::path reference = root / "image" / "references" / (name + ".exr");
    const char* bless = std::getenv("VOLSHADOW_BLESS");
    if (bless != nullptr && std::string(bless) == "1") {
        writeImage(reference, image);
        GTEST_SKIP() << "blessed " << reference;
    }
    ASSERT_TRUE(std::filesystem::exists(reference))
        << reference << " is missing: run VOLSHADOW_BLESS=1 ctest -L image and look at it";
    const FloatImage expected = readImage(reference);
    const ImageDiff diff = compareImages(image, expected);
    if (!(diff.relativeL1 <= c.bound)) {
        const std::filesystem::path out =
            std::filesystem::path(VOLSHADOW_BINARY_DIR) / "image-output";
        std::filesystem::create_directories(out);
        writeImage(out / (name + ".exr"), image);
        writeImage(out / (name + ".png"), image);
        writeImage(out / (name + "_diff.exr"), diffImage(image, expected));
        ADD_FAILURE() << name << ": relative L1 " << diff.relativeL1 << " > bound " << c.bound
                      << " (max |a-r| " << diff.maxAbs << " at " << diff.worstX << ","
                      << diff.worstY << "); new image and diff in " << out;
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ImageTest, ::testing::ValuesIn(kCases),
                         [](const auto& p) { return caseName(p.param); });

}  // namespace
}  // namespace vs::test
