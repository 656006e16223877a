// The GPU layouts of the min-max passes (engine/passes/minmax): the tree atlas (every level
// in one texture, origins from a formula the shader evaluates) and the packed tables (four
// SVD terms a texel), checked against the CPU tables they are made from.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "minmax/epipolar_setup.hpp"
#include "minmax/scattering_tables.hpp"
#include "passes/minmax/gpu_tables.hpp"
#include "passes/minmax/tree_atlas.hpp"
#include "support/test_scenes.hpp"

namespace {

using vs::passes::GpuTables;
using vs::passes::TreeAtlas;

// Level k's origin as shaders/minmax/minmax.glsl computes it from the node size 2^k.
glm::vec2 shaderOrigin(const TreeAtlas& a, uint32_t level) {
    const float inverseSize = std::exp2(-float(level));
    return glm::vec2(a.formula.x - a.formula.y * inverseSize, 0.0f);
}

void expectTreeFits(uint32_t columns, uint32_t slices) {
    SCOPED_TRACE(testing::Message() << columns << " columns, " << slices << " slices");
    const TreeAtlas a = vs::passes::layoutTreeAtlas(columns, slices);
    ASSERT_EQ(a.width.size(), a.origin.size());
    ASSERT_GE(a.width.size(), 2u) << "level 1 is always there: S lives in it";
    EXPECT_EQ(a.width.front(), columns);
    EXPECT_EQ(a.width.back(), 1u);
    EXPECT_EQ(a.levels, columns == 1 ? 1u : uint32_t(a.width.size()));
    // The origins of levels >= 1 start with level 1 at x = 0; each level is half as wide in
    // texels as the one below (two children a texel), ceil(columns / 2^k).
    EXPECT_EQ(a.origin[1], glm::uvec2(0));
    EXPECT_LE(a.atlasWidth, 4096u);
    EXPECT_EQ(a.atlasHeight, slices);
    EXPECT_GE(a.atlasWidth, columns) << "a spot light's fragment rectify covers columns";
    for (uint32_t k = 1; k < a.width.size(); ++k) {
        EXPECT_EQ(a.width[k], (columns + (1u << k) - 1) >> k) << "level " << k;
        EXPECT_EQ(a.width[k], (a.width[k - 1] + 1) / 2) << "level " << k;
        EXPECT_EQ(glm::vec2(a.origin[k]), shaderOrigin(a, k)) << "level " << k;
        EXPECT_LE(a.origin[k].x + a.width[k], a.atlasWidth) << "level " << k;
        // No two levels share a texel (one band of rows: apart along x).
        for (uint32_t j = 1; j < k; ++j) {
            const bool apart = a.origin[j].x + a.width[j] <= a.origin[k].x ||
                               a.origin[k].x + a.width[k] <= a.origin[j].x;
            EXPECT_TRUE(apart) << "levels " << j << " and " << k << " overlap";
        }
    }
}

TEST(MinmaxTreeAtlas, EveryLevelFitsWithoutOverlapAndTheShaderFindsIt) {
    for (uint32_t columns : {1u, 2u, 3u, 4u, 7u, 13u, 64u, 1000u, 1023u, 1024u, 1025u, 2048u}) {
        expectTreeFits(columns, 1024);
    }
    for (uint32_t columns : {2049u, 3000u, 4095u, 4096u}) {
        expectTreeFits(columns, 4096);  // one band of rows: every slice count fits
    }
}

TEST(MinmaxTreeAtlas, SmallTreesHaveTheWidthsAndOriginsOfTheFormula) {
    // 13 columns: W = 16, levels 1 .. 4 of 7, 4, 2, 1 texels at x = 0, 8, 12, 14.
    const TreeAtlas a = vs::passes::layoutTreeAtlas(13, 3);
    EXPECT_EQ(a.levels, 5u);
    EXPECT_EQ(a.width, (std::vector<uint32_t>{13, 7, 4, 2, 1}));
    const std::vector<glm::uvec2> origins{{0, 0}, {0, 0}, {8, 0}, {12, 0}, {14, 0}};
    EXPECT_EQ(a.origin, origins);
    EXPECT_EQ(a.atlasWidth, 15u);
    EXPECT_EQ(a.atlasHeight, 3u);
    // One column: no level above S, but a level-1 texel to hold it.
    const TreeAtlas one = vs::passes::layoutTreeAtlas(1, 2);
    EXPECT_EQ(one.levels, 1u);
    EXPECT_EQ(one.width, (std::vector<uint32_t>{1, 1}));
    EXPECT_EQ(one.atlasWidth, 1u);
}

TEST(MinmaxTreeAtlas, RefusesATreeAboveTheTextureLimitNamingTheFields) {
    try {
        vs::passes::layoutTreeAtlas(3000, 4097);
        FAIL() << "a tree of 4097 rows was accepted";
    } catch (const vs::Error& e) {
        const std::string message = e.what();
        EXPECT_EQ(e.field(), "minmax.slices") << message;
        EXPECT_EQ(e.value(), "4097") << message;
    }
    EXPECT_THROW(vs::passes::layoutTreeAtlas(4097, 16), vs::Error);
    EXPECT_THROW(vs::passes::layoutTreeAtlas(0, 16), vs::Error);
    // 4095 columns x 4096 slices, which the old layout (S beside the levels, or the levels in
    // a second band) refused, fits: the atlas is 4096 x 4096.
    const TreeAtlas largest = vs::passes::layoutTreeAtlas(4095, 4096);
    EXPECT_EQ(largest.atlasWidth, 4095u);
    EXPECT_EQ(largest.atlasHeight, 4096u);
}

// Lane group sum as the traversal forms it: the four lanes of texel (bColumn, bRow) of a packed
// B table times those of texel (xColumn, xRow) of a packed P table.
float packedLaneSum(const std::vector<float>& b, const std::vector<float>& x, uint32_t bWidth,
                    uint32_t xWidth, uint32_t bColumn, uint32_t xColumn, uint32_t bRow,
                    uint32_t xRow) {
    float sum = 0.0f;
    for (uint32_t lane = 0; lane < 4; ++lane) {
        sum += b[(size_t{bRow} * bWidth + bColumn) * 4 + lane] *
               x[(size_t{xRow} * xWidth + xColumn) * 4 + lane];
    }
    return sum;
}

// sum_i B_i(beta_k) P_i(edge j) per channel, from the CPU tables.
glm::dvec3 cpuSum(const vs::minmax::ScatteringTables& t, uint32_t k, uint32_t j) {
    glm::dvec3 sum(0.0);
    for (uint32_t i = 0; i < t.terms; ++i) {
        for (int c = 0; c < 3; ++c) {
            sum[c] += double(t.b[(size_t{i} * t.betaTableSize + k) * 4 + c]) *
                      double(t.p[(size_t{i} * (t.columns + 1) + j) * 4 + c]);
        }
    }
    return sum;
}

// The same from the packed tables, as the traversal forms it.
glm::dvec3 packedSum(const GpuTables& g, uint32_t k, uint32_t j) {
    glm::dvec3 sum(0.0);
    for (uint32_t c = 0; c < 3; ++c) {
        const uint32_t channel = g.sumChannels > 1 ? c : 0;
        for (uint32_t group = 0; group < g.groups; ++group) {
            const uint32_t row = channel * g.groups + group;
            const uint32_t bRow = (g.kernelChannels > 1 ? channel * g.groups : 0) + group;
            sum[c] += packedLaneSum(g.b, g.p, g.betaTableSize, g.columns + 1, k, j, bRow, row);
        }
        sum[c] *= g.scale[c];
    }
    return sum;
}

void expectPackedMatches(const vs::scene::Scene& scene, uint32_t terms, uint32_t kernelChannels) {
    vs::minmax::MinmaxSettings settings;
    settings.terms = terms;
    settings.columns = 64;
    settings.slices = 64;
    const vs::minmax::EpipolarSetup setup = vs::minmax::makeEpipolarSetup(scene, 64, 48, settings);
    const vs::minmax::ScatteringTables t = vs::minmax::makeScatteringTables(scene, setup, settings);
    const GpuTables g = vs::passes::packTables(t, false);
    SCOPED_TRACE(testing::Message() << terms << " terms");
    EXPECT_EQ(g.groups, (terms + 3) / 4);
    EXPECT_EQ(g.kernelChannels, kernelChannels);
    EXPECT_EQ(g.sumChannels, kernelChannels);
    EXPECT_EQ(g.b.size(), size_t{4} * t.betaTableSize * kernelChannels * g.groups);
    for (uint32_t k = 0; k < t.betaTableSize; k += 7) {
        for (uint32_t j = 0; j <= t.columns; j += 5) {
            const glm::dvec3 want = cpuSum(t, k, j);
            const glm::dvec3 got = packedSum(g, k, j);
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(got[c], want[c], 1e-5 * std::max(1.0, std::abs(want[c])))
                    << "beta " << k << ", edge " << j << ", channel " << c;
            }
        }
    }
}

TEST(MinmaxPackedTables, FourTermsATexelGiveTheSameSumsAsTheCpuTables) {
    vs::scene::Scene grey = vs::test::occluderScene(vs::scene::LightType::Point);
    // sigma_t = 0.3125 in every channel (exact sums), sigma_s coloured.
    grey.medium =
        vs::scene::Medium{glm::dvec3(0.25, 0.125, 0.0625), glm::dvec3(0.0625, 0.1875, 0.25), 0.3};
    for (uint32_t terms : {1u, 4u, 5u, 16u}) {
        expectPackedMatches(grey, terms, 1);  // one sigma_t: one kernel, scaled per channel
    }
    vs::scene::Scene coloured = grey;
    coloured.medium =
        vs::scene::Medium{glm::dvec3(0.2, 0.1, 0.05), glm::dvec3(0.05, 0.1, 0.3), 0.3};
    for (uint32_t terms : {3u, 8u}) {
        expectPackedMatches(coloured, terms, 3);  // three sigma_t: three kernels
    }
}

TEST(MinmaxPackedTables, AColouredLightKeepsThreeSumsAndAChannelWithoutScatteringStaysDark) {
    vs::scene::Scene s = vs::test::occluderScene(vs::scene::LightType::Spot);
    s.medium = vs::scene::Medium{glm::dvec3(0.25, 0.0, 0.125), glm::dvec3(0.0625, 0.3125, 0.1875),
                                 0.0};  // sigma_t = 0.3125 everywhere
    vs::minmax::MinmaxSettings settings;
    settings.columns = 32;
    settings.slices = 32;
    const vs::minmax::EpipolarSetup setup = vs::minmax::makeEpipolarSetup(s, 32, 24, settings);
    const vs::minmax::ScatteringTables t = vs::minmax::makeScatteringTables(s, setup, settings);
    const GpuTables g = vs::passes::packTables(t, true);
    EXPECT_EQ(g.kernelChannels, 1u);
    EXPECT_EQ(g.sumChannels, 3u);
    EXPECT_EQ(g.scale.g, 0.0f);
    EXPECT_GT(g.scale.r, 0.0f);
    for (float v : g.b) {
        EXPECT_TRUE(std::isfinite(v));
    }
}

}  // namespace
