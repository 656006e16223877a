// Image tests: every shipped scene rendered on lavapipe and compared with a stored reference
// image (tests/image/references/*.exr).
//
// Metrics: relative L1 = sum |a - r| / sum |r| over all channels of the AOV, and the worst
// 16x16 tile's share of it (tileError below), so that a local regression is not diluted by the
// rest of the image; any NaN or Inf in the new image fails the test. Cases of a GPU method
// also check that the graph ran the form (fragment or compute) the case names. A failing case
// writes the new image and |a - r| into build/tests/image-output/ (EXR and PNG) so a developer can
// look at them.
//
// Re-bless after an intended change:  VOLSHADOW_BLESS=1 ctest --test-dir build -L image
// (then look at the new references before committing them).

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

#include <fmt/format.h>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "image/image_io.hpp"
#include "render/renderer.hpp"
#include "scene/gltf_loader.hpp"
#include "support/pass_forms.hpp"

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

// A tile's error: sum over the tile of |a - r| over the tile's own sum of |r|, or over a mean
// tile's (the image's sum over the number of tiles) where the tile is darker, so that a black
// tile is judged against the image's light, not against 0. A change by the same fraction
// everywhere (what another LLVM's float contraction or libm does) gives that fraction in every
// tile and in the whole image alike; a change confined to a few tiles is diluted in the whole
// image by the number of tiles (192 at 256x192) but not in its tiles.
constexpr uint32_t kTile = 16;
// A tile may differ by twice the whole image's bound: rounding differences spread unevenly.
// Measured on this machine: 0 (bit for bit the references) except the window_room and canopy
// min-max images, whose references predate small intended changes of the method (worst tile
// 7.5e-4 and 2.5e-4, whole image 1.3e-4 and 1.9e-5).
constexpr double kTileBoundPerImageBound = 2.0;

double worstTileError(const FloatImage& a, const FloatImage& r) {
    const uint32_t tilesX = (a.width + kTile - 1) / kTile;
    const uint32_t tilesY = (a.height + kTile - 1) / kTile;
    std::vector<double> diff(size_t{tilesX} * tilesY, 0.0), light(diff.size(), 0.0);
    double total = 0.0;
    for (uint32_t y = 0; y < a.height; ++y) {
        for (uint32_t x = 0; x < a.width; ++x) {
            const size_t tile = size_t{y / kTile} * tilesX + x / kTile;
            for (uint32_t c = 0; c < a.channelCount(); ++c) {
                diff[tile] += std::abs(double(a.at(x, y, c)) - double(r.at(x, y, c)));
                light[tile] += std::abs(double(r.at(x, y, c)));
                total += std::abs(double(r.at(x, y, c)));
            }
        }
    }
    const double meanTile = total / double(diff.size());
    double worst = 0.0;
    for (size_t t = 0; t < diff.size(); ++t) {
        const double scale = std::max(light[t], meanTile);
        worst = std::max(worst, scale > 0.0 ? diff[t] / scale : (diff[t] > 0.0 ? HUGE_VAL : 0.0));
    }
    return worst;
}

// gtest prints a case by its name, not its bytes.
void PrintTo(const ImageCase& c, std::ostream* os) {
    *os << caseName(c);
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
    const render::FrameResult frame = renderer.render(settings);
    const FloatImage& image = frame.image;
    ASSERT_EQ(countNonFinite(image), 0u) << "NaN or Inf in the rendered image";
    if (c.method == render::Method::Raymarch) {
        EXPECT_TRUE(ranInForm(frame, "raymarch", c.path));
    } else if (c.method == render::Method::Minmax) {
        // Nothing shadows the view of a scene without geometry: the one unshadowed pass.
        EXPECT_TRUE(ranInForm(
            frame, scene.hasGeometry() ? "minmax scatter" : "minmax unshadowed scatter", c.path));
    }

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
    const double tileError = worstTileError(image, expected);
    const double tileBound = kTileBoundPerImageBound * c.bound;
    std::cout << name << ": relative L1 " << diff.relativeL1 << ", worst tile " << tileError
              << ", max |a-r| " << diff.maxAbs << "\n";
    if (!(diff.relativeL1 <= c.bound) || !(tileError <= tileBound)) {
        const std::filesystem::path out =
            std::filesystem::path(VOLSHADOW_BINARY_DIR) / "image-output";
        std::filesystem::create_directories(out);
        writeImage(out / (name + ".exr"), image);
        writeImage(out / (name + ".png"), image);
        writeImage(out / (name + "_diff.exr"), diffImage(image, expected));
        ADD_FAILURE() << name << ": relative L1 " << diff.relativeL1 << " (bound " << c.bound
                      << "), worst 16x16 tile " << tileError << " (bound " << tileBound
                      << "), max |a-r| " << diff.maxAbs << " at " << diff.worstX << ","
                      << diff.worstY << "; new image and diff in " << out;
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ImageTest, ::testing::ValuesIn(kCases),
                         [](const auto& p) { return caseName(p.param); });

}  // namespace
}  // namespace vs::test
