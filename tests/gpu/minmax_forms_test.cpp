// The two forms of the min-max passes (engine/passes/minmax/minmax_forms.hpp): every pass in
// fragment form (the DX9 profile), every pass in compute form, and mixed assignments, on each
// shipped scene (between them every light shape: spot, point, projector spot, directional,
// nothing in view casting a shadow) and on the unculled graph (rectification without
// geometry, the epipole march in every frame). Each frame is asserted to have run the forms
// asked for, and compared:
//   - the scatter AOV between the forms;
//   - the intermediates between the forms: the rectified map S (level 1 of the atlas, two
//     columns a texel), every level of the tree (only the texels of the level rectangles: the
//     rest of the atlas is not written, or, by a spot light's fragment rectify, zero, and
//     LVP_POISON_MEMORY fills it), T, a spot light's per-row prefix sums;
//   - against the CPU twin (engine/minmax): each GPU texel holds the two children of its node
//     in buildMinmaxTree of the GPU's own S exactly (tree_atlas.hpp; a lone last child in both
//     halves); the GPU's S matches rectifyShadowMap on the read-back shadow map.
//
// Bounds, measured on lavapipe at 128x96 with the default min-max settings, and why:
//   - forms: the two forms of a pass run the same GLSL functions; only the prefix sums add in
//     another order (chunk sums and a scan of the chunk totals against radix-8 log steps).
//     Measured: the scatter AOVs agree to 3.6e-7 relative L1 (colonnade; projector 8.7e-8; 0
//     elsewhere), max 5.3e-7 of the image's largest value; S, the tree and T agree exactly;
//     the prefix tables to 9.1e-8 relative L1, max 5.1e-7 of their largest value. Bound:
//     boundFromMeasured (its kRoundingFloor, 2e-5, covers float rounding and another compiler's
//     contraction) on L1, 1e-5 of the largest value on the max.
//   - CPU twin: the tree is min and max of floats, exact. S: the CPU's float atan2/sin/cos
//     against the shader's, and a shadow-map lookup that can round to the neighbouring texel
//     at a texel edge: the median texel agrees to float rounding (measured <= 1.1e-6 rad,
//     bound 1e-5) and a few texels by more (measured <= 0.0014% of them by more than 1e-3
//     rad, canopy; bound 0.01%: another compiler may move other texels across an edge).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include <fmt/format.h>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "minmax/minmax_emulator.hpp"
#include "passes/minmax/tree_atlas.hpp"
#include "render/renderer.hpp"
#include "scene/light_projection.hpp"
#include "support/measured_bound.hpp"
#include "support/pass_forms.hpp"
#include "support/shipped_scenes.hpp"

namespace vs::test {
namespace {

using fg::PassForm;
using passes::MinmaxForms;
using passes::MinmaxPass;

constexpr double kMaxOfLargest = 1e-5;  // forms: max |a - b| over the largest |value|
// CPU twin, S: the fraction of texels more than 1e-3 rad from the CPU's (header comment).
constexpr double kSOffFraction = 1e-4;

struct Case {
    const char* scene;
    bool cullEffects;
};

std::string caseName(const Case& c) {
    return std::filesystem::path(c.scene).stem().string() + (c.cullEffects ? "" : "_unculled");
}

void PrintTo(const Case& c, std::ostream* os) {
    *os << caseName(c);
}

/// The forms a frame is rendered in: every pass fragment, every pass compute, and two mixes
/// (each pass in the other form in the second), so that every pair of neighbouring passes
/// meets in both orders.
struct Assignment {
    const char* name;
    MinmaxForms forms;
};

std::vector<Assignment> assignments() {
    MinmaxForms mixed = MinmaxForms::all(PassForm::Fragment);
    mixed[MinmaxPass::Rectify] = PassForm::Compute;
    mixed[MinmaxPass::Prefix] = PassForm::Compute;
    mixed[MinmaxPass::Epipole] = PassForm::Compute;
    MinmaxForms mixedOther = MinmaxForms::all(PassForm::Compute);
    for (size_t i = 0; i < passes::kMinmaxPassCount; ++i) {
        mixedOther.forms[i] =
            mixed.forms[i] == PassForm::Compute ? PassForm::Fragment : PassForm::Compute;
    }
    return {{"fragment", MinmaxForms::all(PassForm::Fragment)},
            {"compute", MinmaxForms::all(PassForm::Compute)},
            {"mixed", mixed},
            {"mixed-other", mixedOther}};
}

render::RenderSettings settingsFor(const Case& c, const MinmaxForms& forms) {
    render::RenderSettings s;
    s.width = 128;
    s.height = 96;
    s.method = render::Method::Minmax;
    s.aov = render::Aov::Scatter;
    s.cullEffects = c.cullEffects;
    s.readIntermediates = true;
    for (size_t i = 0; i < passes::kMinmaxPassCount; ++i) {
        s.passForms[std::string(passes::kMinmaxPassNames[i])] = forms.forms[i];
    }
    return s;
}

/// The logical pass a graph pass belongs to, or none (shadow map, camera, upload, read-backs).
std::optional<MinmaxPass> logicalPass(const std::string& name) {
    if (name == "rectify" || name == "rectify T") {
        return MinmaxPass::Rectify;
    }
    if (name == "minmax tree" || name == "minmax merge" || name.starts_with("minmax level")) {
        return MinmaxPass::Tree;
    }
    if (name.starts_with("prefix")) {
        return MinmaxPass::Prefix;
    }
    if (name == "minmax scatter") {
        return MinmaxPass::Scatter;
    }
    if (name == "epipole march") {
        return MinmaxPass::Epipole;
    }
    if (name == "minmax unshadowed scatter") {
        return MinmaxPass::Unshadowed;
    }
    return std::nullopt;
}

/// Every min-max pass of the frame ran in the form asked for, and the frame has a scatter pass.
void expectForms(const render::FrameResult& frame, const MinmaxForms& forms,
                 const std::string& label) {
    bool scattered = false;
    for (const RanPass& pass : passesThatRan(frame.graphText)) {
        const std::optional<MinmaxPass> logical = logicalPass(pass.name);
        if (!logical) {
            continue;
        }
        scattered =
            scattered || *logical == MinmaxPass::Scatter || *logical == MinmaxPass::Unshadowed;
        EXPECT_TRUE(ranInForm(frame, pass.name, forms[*logical])) << label;
    }
    EXPECT_TRUE(scattered) << label << ": no scattering pass ran\n" << frame.graphText;
}

struct Difference {
    double relativeL1 = 0.0;
    double maxOfLargest = 0.0;  ///< max |a - b| / max |b|
};

Difference difference(std::span<const float> a, std::span<const float> b) {
    double sum = 0.0, sumB = 0.0, maxDiff = 0.0, largest = 0.0;
    for (size_t i = 0; i < b.size(); ++i) {
        const double d = std::abs(double(a[i]) - double(b[i]));
        sum += d;
        sumB += std::abs(double(b[i]));
        maxDiff = std::max(maxDiff, d);
        largest = std::max(largest, std::abs(double(b[i])));
    }
    return {sumB > 0.0 ? sum / sumB : sum, largest > 0.0 ? maxDiff / largest : maxDiff};
}

size_t nonFinite(std::span<const float> values) {
    return size_t(
        std::count_if(values.begin(), values.end(), [](float v) { return !std::isfinite(v); }));
}

std::vector<float> rgb(const FloatImage& image) {
    std::vector<float> out;
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            for (uint32_t c = 0; c < 3; ++c) {
                out.push_back(image.at(x, y, c));
            }
        }
    }
    return out;
}

/// The texels of every tree level's rectangle (levels 1 .. levels - 1), level by level, row
/// by row: what the passes write.
std::vector<float> treeTexels(const render::ReadBackImage& atlasImage,
                              const passes::TreeAtlas& atlas, uint32_t slices, size_t levels) {
    std::vector<float> out;
    for (size_t k = 1; k < levels; ++k) {
        for (uint32_t r = 0; r < slices; ++r) {
            for (uint32_t n = 0; n < atlas.width[k]; ++n) {
                const size_t at =
                    (size_t(atlas.origin[k].y + r) * atlasImage.width + atlas.origin[k].x + n) * 4;
                out.insert(out.end(), atlasImage.texels.begin() + long(at),
                           atlasImage.texels.begin() + long(at + 4));
            }
        }
    }
    return out;
}

/// The RGBA texels of the columns x slices rectangle at the atlas origin (T).
std::vector<float> columnTexels(const render::ReadBackImage& image, uint32_t columns,
                                uint32_t slices) {
    std::vector<float> out;
    for (uint32_t r = 0; r < slices; ++r) {
        const size_t row = size_t(r) * image.width * image.channels;
        out.insert(out.end(), image.texels.begin() + long(row),
                   image.texels.begin() + long(row + size_t(columns) * image.channels));
    }
    return out;
}

/// S from level 1 of the read-back atlas (texel n: S_2n twice, S_2n+1 twice): from the mins
/// and, second, from the maxes.
std::vector<minmax::RectifiedMap> gpuRectified(const render::ReadBackImage& atlasImage,
                                               const minmax::EpipolarSetup& setup) {
    std::vector<minmax::RectifiedMap> maps(
        2, minmax::RectifiedMap{.slices = setup.slices, .columns = setup.columns});
    for (uint32_t r = 0; r < setup.slices; ++r) {
        for (uint32_t j = 0; j < setup.columns; ++j) {
            const size_t at = (size_t(r) * atlasImage.width + j / 2) * 4 + (j % 2) * 2;
            maps[0].s.push_back(atlasImage.texels[at]);
            maps[1].s.push_back(atlasImage.texels[at + 1]);
        }
    }
    return maps;
}

/// Texels of the read-back tree that do not hold their node's two children of
/// buildMinmaxTree(s) exactly (a lone last child in both halves; level 1 checks S itself).
size_t treeMismatches(const render::ReadBackImage& atlasImage, const passes::TreeAtlas& atlas,
                      const minmax::RectifiedMap& s) {
    const minmax::MinmaxTree cpuTree = minmax::buildMinmaxTree(s);
    EXPECT_EQ(cpuTree.levels, atlas.levels);
    size_t mismatches = 0;
    for (size_t k = 1; k < atlas.width.size(); ++k) {
        const uint32_t below = atlas.width[k - 1];
        for (uint32_t r = 0; r < s.slices; ++r) {
            for (uint32_t n = 0; n < atlas.width[k]; ++n) {
                const auto child = [&](uint32_t m) {
                    return minmax::minmaxNode(cpuTree, s, r, uint32_t(k - 1),
                                              std::min(m, below - 1));
                };
                const glm::vec4 want(child(2 * n), child(2 * n + 1));
                const size_t at =
                    (size_t(atlas.origin[k].y + r) * atlasImage.width + atlas.origin[k].x + n) * 4;
                for (int c = 0; c < 4; ++c) {
                    mismatches += want[c] != atlasImage.texels[at + size_t(c)];
                }
            }
        }
    }
    return mismatches;
}

const render::ReadBackImage* find(const render::FrameResult& frame, const std::string& name) {
    auto found = frame.intermediates.find(name);
    return found == frame.intermediates.end() ? nullptr : &found->second;
}

class MinmaxFormsParity : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(MinmaxFormsParity, FormsAgreeAndMatchTheCpuTwin) {
    const Case c = GetParam();
    const scene::Scene scene = shipped(c.scene);
    render::Renderer renderer(context(), scene);
    const std::vector<Assignment> forms = assignments();
    std::vector<render::FrameResult> frames;
    for (const Assignment& a : forms) {
        frames.push_back(renderer.render(settingsFor(c, a.forms)));
        expectForms(frames.back(), a.forms, a.name);
        EXPECT_EQ(countNonFinite(frames.back().image), 0u) << a.name << ": NaN or Inf";
    }
    const render::FrameResult& fragment = frames[0];
    const std::vector<float> reference = rgb(fragment.image);
    ASSERT_GT(*std::max_element(reference.begin(), reference.end()), 0.0f)
        << "a black scatter AOV compares nothing";

    const render::RenderSettings base = settingsFor(c, forms[0].forms);
    const minmax::EpipolarSetup setup =
        minmax::makeEpipolarSetup(scene, base.width, base.height, base.minmax);
    const passes::TreeAtlas atlas = passes::layoutTreeAtlas(setup.columns, setup.slices);
    const render::ReadBackImage* fragmentTree = find(fragment, "tree");
    const size_t levels = fragmentTree != nullptr ? atlas.width.size() : 0;  // texel levels + 1

    for (size_t i = 1; i < frames.size(); ++i) {
        const std::string label = fmt::format("{} vs fragment", forms[i].name);
        const Difference aov = difference(rgb(frames[i].image), reference);
        std::cout << caseName(c) << " " << label << ": scatter relative L1 " << aov.relativeL1
                  << ", max " << aov.maxOfLargest << " of the largest\n";
        EXPECT_LE(aov.relativeL1, boundFromMeasured(3.6e-7)) << label;
        EXPECT_LE(aov.maxOfLargest, kMaxOfLargest) << label;

        for (const char* name : {"rectified", "tree", "rectified-T", "prefix"}) {
            const render::ReadBackImage* a = find(frames[i], name);
            const render::ReadBackImage* b = find(fragment, name);
            ASSERT_EQ(a == nullptr, b == nullptr) << label << ": " << name;
            if (a == nullptr) {
                continue;
            }
            std::vector<float> ta, tb;
            if (std::string(name) == "tree" || std::string(name) == "rectified") {
                const size_t n = std::string(name) == "tree" ? levels : 2;  // level 1: S
                ta = treeTexels(*a, atlas, setup.slices, n);
                tb = treeTexels(*b, atlas, setup.slices, n);
            } else if (std::string(name) == "rectified-T") {
                ta = columnTexels(*a, setup.columns, setup.slices);
                tb = columnTexels(*b, setup.columns, setup.slices);
            } else {
                ta = a->texels;  // the prefix table is written whole
                tb = b->texels;
            }
            EXPECT_EQ(nonFinite(ta), 0u) << label << ": " << name;
            const Difference d = difference(ta, tb);
            std::cout << "  " << name << ": relative L1 " << d.relativeL1 << ", max "
                      << d.maxOfLargest << " of the largest\n";
            EXPECT_LE(d.relativeL1, boundFromMeasured(9.1e-8)) << label << ": " << name;
            EXPECT_LE(d.maxOfLargest, kMaxOfLargest) << label << ": " << name;
        }
    }

    // The CPU twin, on the fragment frame (the forms agree with it, above).
    const render::ReadBackImage* rectified = find(fragment, "rectified");
    if (rectified == nullptr) {
        return;  // unshadowed point or directional light: nothing rectified
    }
    const std::vector<minmax::RectifiedMap> maps = gpuRectified(*rectified, setup);
    const minmax::RectifiedMap& gpuS = maps[0];
    EXPECT_EQ(maps[1].s, gpuS.s) << "a level-1 texel half whose min and max differ";
    if (fragmentTree != nullptr) {
        EXPECT_EQ(treeMismatches(*fragmentTree, atlas, gpuS), 0u)
            << "tree texels that differ from buildMinmaxTree of the GPU's S";
    }
    const render::ReadBackImage* shadow = find(fragment, "shadow-map");
    if (shadow == nullptr) {
        return;  // no geometry: S is pi everywhere, checked between the forms above
    }
    const scene::LightProjection projection = scene::makeLightProjection(scene);
    const minmax::ShadowMapView map{&projection, shadow->width, shadow->texels};
    const minmax::RectifiedMap cpuS =
        minmax::rectifyShadowMap(scene, setup, map, /*textured=*/false);
    size_t off = 0;
    std::vector<double> errors;
    for (size_t i = 0; i < cpuS.s.size(); ++i) {
        const double e = std::abs(double(cpuS.s[i]) - double(gpuS.s[i]));
        errors.push_back(e);
        off += e > 1e-3;
    }
    std::nth_element(errors.begin(), errors.begin() + long(errors.size() / 2), errors.end());
    const double fraction = double(off) / double(cpuS.s.size());
    std::cout << caseName(c) << " S vs rectifyShadowMap: median " << errors[errors.size() / 2]
              << " rad, " << fraction * 100.0 << "% of texels off by > 1e-3 rad\n";
    EXPECT_LE(errors[errors.size() / 2], 1e-5);
    EXPECT_LE(fraction, kSOffFraction);
}

INSTANTIATE_TEST_SUITE_P(Shipped, MinmaxFormsParity,
                         ::testing::Values(Case{"colonnade.gltf", true},
                                           Case{"window_room.gltf", true},
                                           Case{"projector.gltf", true}, Case{"canopy.gltf", true},
                                           Case{"unshadowed.gltf", true},
                                           Case{"unshadowed.gltf", false},
                                           Case{"canopy.gltf", false}),
                         [](const auto& p) { return caseName(p.param); });

// Trees of an odd column count, in either form: every texel of the read-back atlas holds its
// node's two children of buildMinmaxTree of the GPU's own S (a lone last child in both
// halves), S's halves agree, and the two forms write the same atlas. Point and spot lights
// (a spot light's fragment rectify covers columns for T, the rest level 1).
struct TinyTree {
    const char* scene;
    uint32_t columns;
};

std::string tinyName(const TinyTree& c) {
    return std::filesystem::path(c.scene).stem().string() + "_" + std::to_string(c.columns);
}

void PrintTo(const TinyTree& c, std::ostream* os) {
    *os << tinyName(c);
}

class MinmaxTinyTree : public GpuTest, public ::testing::WithParamInterface<TinyTree> {};

TEST_P(MinmaxTinyTree, TexelsHoldBothChildrenInBothForms) {
    const TinyTree c = GetParam();
    const scene::Scene scene = shipped(c.scene);
    render::Renderer renderer(context(), scene);
    std::vector<std::vector<float>> written;
    for (const PassForm form : {PassForm::Fragment, PassForm::Compute}) {
        const std::string label = form == PassForm::Fragment ? "fragment" : "compute";
        render::RenderSettings s = settingsFor({c.scene, true}, MinmaxForms::all(form));
        s.width = 32;
        s.height = 24;
        s.minmax.columns = c.columns;
        s.minmax.slices = 5;
        const render::FrameResult frame = renderer.render(s);
        expectForms(frame, MinmaxForms::all(form), label);
        EXPECT_EQ(countNonFinite(frame.image), 0u) << label << ": NaN or Inf";
        const minmax::EpipolarSetup setup =
            minmax::makeEpipolarSetup(scene, s.width, s.height, s.minmax);
        ASSERT_EQ(setup.columns, c.columns);
        const passes::TreeAtlas atlas = passes::layoutTreeAtlas(setup.columns, setup.slices);
        const render::ReadBackImage* rectified = find(frame, "rectified");
        const render::ReadBackImage* tree = find(frame, "tree");
        ASSERT_TRUE(rectified != nullptr && tree != nullptr) << label;
        const std::vector<minmax::RectifiedMap> maps = gpuRectified(*rectified, setup);
        EXPECT_EQ(maps[1].s, maps[0].s) << label << ": a level-1 half whose min and max differ";
        // Not all lit or all dark: a row with both, so that merges choose.
        EXPECT_NE(*std::min_element(maps[0].s.begin(), maps[0].s.end()),
                  *std::max_element(maps[0].s.begin(), maps[0].s.end()))
            << label;
        EXPECT_EQ(treeMismatches(*tree, atlas, maps[0]), 0u) << label;
        written.push_back(treeTexels(*tree, atlas, setup.slices, atlas.width.size()));
    }
    EXPECT_EQ(written[0], written[1]) << "the forms wrote different trees";
}

INSTANTIATE_TEST_SUITE_P(OddColumns, MinmaxTinyTree,
                         ::testing::Values(TinyTree{"window_room.gltf", 7},
                                           TinyTree{"window_room.gltf", 13},
                                           TinyTree{"colonnade.gltf", 7},
                                           TinyTree{"colonnade.gltf", 13}),
                         [](const auto& p) { return tinyName(p.param); });

}  // namespace
}  // namespace vs::test
