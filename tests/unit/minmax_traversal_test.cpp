// The min-max mipmap and its stackless traversal on synthetic rows: node values against brute
// force, lit runs equal to the brute-force lit set for any width, node counts within
// (segments and transitions) * log2(W), the bound-hit march, and the reads of the GPU's
// texels of two children (an iteration visiting two nodes, meeting two edges).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "minmax/minmax_tree_cpu.hpp"
#include "minmax/traversal_cpu.hpp"

namespace {

using vs::minmax::MinmaxTree;
using vs::minmax::RectifiedMap;

struct LitRun {
    float a, b;
    bool operator==(const LitRun&) const = default;
};

// Rows of piecewise-constant S with random run lengths (some rows all lit or all dark).
RectifiedMap syntheticMap(uint32_t width, uint32_t slices, std::mt19937& rng) {
    RectifiedMap m;
    m.columns = width;
    m.slices = slices;
    m.s.resize(size_t{width} * slices);
    std::uniform_real_distribution<float> value(0.0f, 3.0f);
    std::geometric_distribution<int> length(0.08);
    for (uint32_t r = 0; r < slices; ++r) {
        uint32_t j = 0;
        while (j < width) {
            const float v = r == 0 ? 3.1f : r == 1 ? 0.0f : value(rng);
            const uint32_t n = 1 + static_cast<uint32_t>(length(rng));
            for (uint32_t k = 0; k < n && j < width; ++k, ++j) {
                m.s[size_t{r} * width + j] = v;
            }
        }
    }
    return m;
}

std::vector<LitRun> bruteForce(const RectifiedMap& m, uint32_t row, float beta, float xEnd) {
    std::vector<LitRun> runs;
    xEnd = std::clamp(xEnd, 0.0f, float(m.columns));
    // A partial last column is judged by the last column whose centre is not beyond x_end
    // (traversal_cpu.hpp: a ray ending on a lit surface is lit up to its end).
    const auto cLast = static_cast<uint32_t>(std::max(std::floor(xEnd - 0.5f), 0.0f));
    for (uint32_t j = 0; float(j) < xEnd; ++j) {
        const uint32_t judged = float(j + 1) > xEnd ? cLast : j;
        if (m.s[size_t{row} * m.columns + judged] > beta) {
            const float b = std::min(float(j + 1), xEnd);
            if (!runs.empty() && runs.back().b == float(j)) {
                runs.back().b = b;
            } else {
                runs.push_back({float(j), b});
            }
        }
    }
    return runs;
}

std::vector<LitRun> traverse(const MinmaxTree& tree, const RectifiedMap& m, uint32_t row,
                             float beta, float xEnd, uint32_t maxIterations, uint32_t steps,
                             vs::minmax::TraversalResult* result = nullptr) {
    std::vector<LitRun> runs;
    const auto r = vs::minmax::traverseRow(tree, m, row, beta, xEnd, maxIterations, steps,
                                           [&](float a, float b) {
                                               runs.push_back({a, b});
                                           });
    if (result) {
        *result = r;
    }
    return runs;
}

TEST(MinmaxTree, NodesHoldMinAndMaxOfTheirColumnsForAnyWidth) {
    std::mt19937 rng(3);
    for (const uint32_t width : {1u, 2u, 3u, 7u, 100u, 1000u, 1024u, 1025u}) {
        const RectifiedMap m = syntheticMap(width, 4, rng);
        const MinmaxTree tree = vs::minmax::buildMinmaxTree(m);
        EXPECT_EQ(tree.width.back(), 1u);
        EXPECT_EQ(
            tree.levels,
            width == 1 ? 1u : 1u + static_cast<uint32_t>(std::ceil(std::log2(double(width)))));
        for (uint32_t r = 0; r < m.slices; ++r) {
            for (uint32_t k = 0; k < tree.levels; ++k) {
                for (uint32_t n = 0; n < tree.width[k]; ++n) {
                    float lo = 1e9f, hi = -1e9f;
                    for (uint32_t j = n << k; j < std::min((n + 1) << k, width); ++j) {
                        lo = std::min(lo, m.s[size_t{r} * width + j]);
                        hi = std::max(hi, m.s[size_t{r} * width + j]);
                    }
                    const glm::vec2 node = vs::minmax::minmaxNode(tree, m, r, k, n);
                    ASSERT_EQ(node.x, lo) << width << " " << k << " " << n;
                    ASSERT_EQ(node.y, hi) << width << " " << k << " " << n;
                }
            }
        }
    }
}

TEST(MinmaxTraversal, LitRunsEqualTheBruteForceSet) {
    std::mt19937 rng(11);
    for (const uint32_t width : {1u, 3u, 7u, 100u, 1000u, 1024u}) {
        SCOPED_TRACE(width);
        const RectifiedMap m = syntheticMap(width, 12, rng);
        const MinmaxTree tree = vs::minmax::buildMinmaxTree(m);
        std::uniform_real_distribution<float> beta(0.0f, 3.0f);
        std::uniform_real_distribution<float> end(-0.5f, float(width) + 0.5f);
        const double log2w = std::max(1.0, std::ceil(std::log2(double(width))));
        for (int trial = 0; trial < 400; ++trial) {
            const uint32_t row = static_cast<uint32_t>(trial) % m.slices;
            const float b = trial % 7 == 0 ? m.s[size_t{row} * width] : beta(rng);  // ties too
            float xEnd = end(rng);
            if (trial % 5 == 0) {
                xEnd = std::floor(std::clamp(xEnd, 0.0f, float(width)));  // on an edge
            }
            vs::minmax::TraversalResult result;
            const std::vector<LitRun> runs = traverse(tree, m, row, b, xEnd, 100000, 64, &result);
            ASSERT_EQ(runs, bruteForce(m, row, b, xEnd)) << trial;
            EXPECT_FALSE(result.boundHit);
            // Uniform segments and transitions (lit <-> shadowed) over the walked columns.
            const float cEnd =
                std::min(std::floor(std::clamp(xEnd, 0.0f, float(width))), float(width) - 1.0f);
            uint32_t transitions = 0;
            for (uint32_t j = 1; float(j) < cEnd; ++j) {
                transitions +=
                    (m.s[size_t{row} * width + j] > b) != (m.s[size_t{row} * width + j - 1] > b);
            }
            const double bound = (2.0 * (transitions + 1) + transitions) * log2w + 1.0;
            EXPECT_LE(result.iterations, bound) << trial << " transitions " << transitions;
        }
    }
}

TEST(MinmaxTraversal, BoundHitMarchFinishesTheRay) {
    std::mt19937 rng(5);
    const uint32_t width = 1000;
    const RectifiedMap m = syntheticMap(width, 8, rng);
    const MinmaxTree tree = vs::minmax::buildMinmaxTree(m);
    const auto litLength = [](const std::vector<LitRun>& runs) {
        double sum = 0.0;
        for (const LitRun& r : runs) {
            sum += r.b - r.a;
        }
        return sum;
    };
    int hits = 0;
    for (uint32_t row = 2; row < m.slices; ++row) {
        for (const float beta : {0.5f, 1.5f, 2.5f}) {
            const float xEnd = 987.25f;
            const std::vector<LitRun> full = traverse(tree, m, row, beta, xEnd, 100000, 64);
            // Enough steps for one column each: the march is exact.
            vs::minmax::TraversalResult result;
            const std::vector<LitRun> exact = traverse(tree, m, row, beta, xEnd, 8, 4096, &result);
            EXPECT_TRUE(result.boundHit);
            hits += result.boundHit;
            EXPECT_EQ(exact, full);
            EXPECT_EQ(result.runs, exact.size());  // the count volshadow-walk-stats reports
            // 64 steps of 16 columns: each transition moves by less than a step.
            const std::vector<LitRun> coarse = traverse(tree, m, row, beta, xEnd, 8, 64, &result);
            uint32_t transitions = 0;
            for (uint32_t j = 1; j < width; ++j) {
                transitions += (m.s[size_t{row} * width + j] > beta) !=
                               (m.s[size_t{row} * width + j - 1] > beta);
            }
            EXPECT_LE(std::abs(litLength(coarse) - litLength(full)), 16.0 * transitions + 1e-3);
        }
    }
    EXPECT_GT(hits, 0);
}

TEST(MinmaxTraversal, AllLitAndAllDarkRowsCostOneRead) {
    std::mt19937 rng(1);
    const uint32_t width = 1000;
    const RectifiedMap m = syntheticMap(width, 2, rng);  // row 0 all 3.1, row 1 all 0
    const MinmaxTree tree = vs::minmax::buildMinmaxTree(m);
    vs::minmax::TraversalResult result;
    EXPECT_EQ(traverse(tree, m, 0, 1.0f, 999.5f, 512, 64, &result),
              (std::vector<LitRun>{{0.0f, 999.5f}}));
    // [0, 512) and [512, 1024), which holds the end: two nodes, one texel (their parent's).
    EXPECT_EQ(result.iterations, 2u);
    EXPECT_EQ(result.reads, 1u);
    EXPECT_EQ(result.pairedNodes, 1u);
    EXPECT_EQ(result.runs, 1u);
    EXPECT_TRUE(traverse(tree, m, 1, 1.0f, 999.5f, 512, 64, &result).empty());
    EXPECT_EQ(result.runs, 0u);
    EXPECT_EQ(result.iterations, 2u);
    EXPECT_EQ(result.reads, 1u);
    EXPECT_TRUE(traverse(tree, m, 0, 1.0f, 0.0f, 512, 64, &result).empty());
    EXPECT_EQ(result.iterations, 0u);
    EXPECT_EQ(result.reads, 0u);
    // The bound counts nodes: with room for one, the sibling is left to the march.
    EXPECT_EQ(traverse(tree, m, 0, 1.0f, 999.5f, 1, 64, &result),
              (std::vector<LitRun>{{0.0f, 999.5f}}));
    EXPECT_TRUE(result.boundHit);
    EXPECT_EQ(result.iterations, 1u);
    EXPECT_EQ(result.pairedNodes, 0u);
}

// A row built so that one texel read gives two edges (a shadowed left child closing the run
// its lit sibling then opens again) and the shader's edge buffer (scatter.glsl) ends a round
// at seven edges: [0, 2) lit (one edge: open), then columns 2 .. 15 alternating shadowed and
// lit, two edges a texel of level 1, so that seven wait after columns 2 .. 7.
TEST(MinmaxTraversal, ATexelGivesTwoEdgesAndARoundEndsAtSeven) {
    RectifiedMap m;
    m.columns = 16;
    m.slices = 1;
    for (uint32_t j = 0; j < m.columns; ++j) {
        m.s.push_back(j < 2 || j % 2 == 1 ? 2.0f : 0.5f);
    }
    const MinmaxTree tree = vs::minmax::buildMinmaxTree(m);
    vs::minmax::TraversalResult result;
    const std::vector<LitRun> runs = traverse(tree, m, 0, 1.0f, 16.0f, 1024, 64, &result);
    ASSERT_EQ(runs, bruteForce(m, 0, 1.0f, 16.0f));
    ASSERT_EQ(runs.size(), 8u);  // [0, 2), [3, 4), ..., [13, 14), [15, 16)
    EXPECT_FALSE(result.boundHit);
    // Texels: [0, 8)'s, [0, 4)'s, [0, 2)'s (with [2, 4)), that of columns 2 and 3, [4, 8)'s,
    // [4, 6)'s, columns 4 and 5, [6, 8)'s, columns 6 and 7: nine, and eight the same way for
    // [8, 15) (column 14's right sibling is past c_end = 15), then the partial column's S.
    EXPECT_EQ(result.reads, 18u);
    EXPECT_EQ(result.pairedNodes, 7u);  // [2, 4) after [0, 2), and six columns after theirs
    EXPECT_EQ(result.iterations, result.reads + result.pairedNodes);
    // Seven edges wait after column 7 (one for [0, 2), two a texel of columns since), with no
    // room for fewer than two before: a round of seven; seven again when the loop ends after
    // column 14; then the last round (the partial column's open edge).
    EXPECT_EQ(result.oddRounds, 2u);
    EXPECT_EQ(result.edgeRounds, 3u);
}

}  // namespace
