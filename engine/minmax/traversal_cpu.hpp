#pragma once
// The stackless traversal of one row's min-max mipmap for one camera ray (algorithm.md
// section 6), written the way the fragment shader must do it: float column arithmetic (no
// bitwise operations), integer counters only for the bounded loops.
//
// The ray at angle beta reads its row from column 0 to the end coordinate x_end (gamma_end or
// h_end over the column width, clamped to [0, columns]). A point of column j is lit iff
// S[j] > beta (algorithm.md 4; a node is wholly lit iff min > beta, wholly shadowed iff
// max <= beta). The full columns [0, c_end), c_end = min(floor(x_end), columns - 1), are
// walked in the tree; the last column c_end is partial and is lit over [c_end, x_end] iff
// S[c_last] > beta, c_last = max(floor(x_end - 1/2), 0) the last column whose centre is not
// beyond x_end. Lit stretches are merged into maximal runs and reported once each, so the
// caller pays its prefix-sum reads per run, not per node.
//
// Walk: at column c on level k (node width 2^k), node c / 2^k; mixed: go down one level;
// lit or shadowed: if the node reaches past c_end (it holds c_end, and c_last, which is
// c_end or c_end - 1 >= c) the rest of the ray, partial column included, is that, and the
// walk ends; else step c += 2^k and climb while c is a multiple of 2^(k+1) and
// c + 2^(k+1) <= c_end. A node that reaches past c_end is read rather than split before
// reading: a ray ending in a uniform stretch then finishes in one read where splitting took
// one per binary digit of the stretch. Steps land only on c + 2^k <= c_end < columns, so the
// odd-width end nodes' missing children are never read as if real.
// Reads, as the GPU's tree atlas holds them (engine/passes/minmax/tree_atlas.hpp): a texel
// holds a node's two children, and each iteration reads the texel of the current node's
// parent: the node and its sibling. A left child passed is followed by its right sibling
// (a step after a left child never climbs), taken from the same texel in the same
// iteration; so an iteration visits one or two nodes and meets up to two edges.
// maxIterations bounds the nodes visited (not the reads): after that many, the rest [c, x_end]
// is marched in fallbackSteps steps of q = ceil((c_end + 1 - c) / fallbackSteps) columns,
// each lit iff S at its column min(c + m q + floor(q / 2), c_last) is > beta (exact when
// q = 1).
// The shader (shaders/minmax/scatter.glsl) keeps the edges it meets in a buffer of eight and
// reads them in rounds: its loop stops when seven or more wait (an iteration may add two),
// so a round can end at an odd count; edgeRounds and oddRounds count what it does.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "minmax/minmax_tree_cpu.hpp"

namespace vs::minmax {

/// Where a ray ends in its row (the rule above): the full columns [0, cEnd), then column cEnd
/// over [cEnd, x], lit iff S[cLast] > beta. Incremental integration reads the same.
struct RowEnd {
    float x = 0.0f;        ///< xEnd clamped to [0, columns]
    float cEnd = 0.0f;     ///< min(floor(x), columns - 1)
    float cLast = 0.0f;    ///< max(floor(x - 1/2), 0): the last column whose centre is not beyond x
    bool partial = false;  ///< x > cEnd: the partial column has a length

    RowEnd(float xEnd, uint32_t columns) {
        const float width = float(columns);
        x = std::clamp(xEnd, 0.0f, width);
        cEnd = std::min(std::floor(x), width - 1.0f);
        cLast = std::max(std::floor(x - 0.5f), 0.0f);
        partial = x > cEnd;
    }
    uint32_t end() const { return static_cast<uint32_t>(cEnd); }
    uint32_t last() const { return static_cast<uint32_t>(cLast); }
};

struct TraversalResult {
    /// Nodes the walk visits (maxIterations bounds them; the partial column included).
    uint32_t iterations = 0;
    /// Texel reads of the walk: an iteration of the shader's loop reads one texel, which holds
    /// a node and its sibling (the partial column's read of S included).
    uint32_t reads = 0;
    /// Nodes taken from the texel read for their left sibling: the reads a texel of one node
    /// would have taken besides (docs/results.md).
    uint32_t pairedNodes = 0;
    bool boundHit = false;  ///< the walk stopped at maxIterations and the rest was marched
    uint32_t runs = 0;      ///< maximal lit runs found (each two edges: opened, closed)
    /// Times the shader reads its waiting edges (rounds; at least 1), and those of them that
    /// read an odd count before the end (seven edges waiting when its loop stopped).
    uint32_t edgeRounds = 0;
    uint32_t oddRounds = 0;
};

/// Calls onRun(a, b) (floats, column coordinates, a < b) for each maximal lit run of the ray.
template <typename OnRun>
TraversalResult traverseRow(const MinmaxTree& tree, const RectifiedMap& map, uint32_t row,
                            float beta, float xEnd, uint32_t maxIterations, uint32_t fallbackSteps,
                            OnRun&& onRun) {
    TraversalResult result;
    const float levels = float(tree.levels);
    const RowEnd end(xEnd, map.columns);
    xEnd = end.x;
    const float cEnd = end.cEnd;
    const float* sRow = map.s.data() + size_t{row} * map.columns;
    const auto readS = [&](float column) { return sRow[static_cast<size_t>(column)]; };

    // The shader's edge buffer (scatter.glsl): edges waiting, and reading them.
    uint32_t waiting = 0;
    const auto readWaiting = [&]() {
        ++result.edgeRounds;
        waiting = 0;
    };
    float runStart = -1.0f;  // < 0: no open run
    // A stretch starting at column coordinate a, lit or not: opens or closes the run.
    const auto visit = [&](bool lit, float a) {
        if (lit == (runStart >= 0.0f)) {
            return;
        }
        if (lit) {
            runStart = a;
        } else {
            onRun(runStart, a);
            ++result.runs;
            runStart = -1.0f;
        }
        ++waiting;
    };

    float c = 0.0f;
    float level = 0.0f;  // k
    float size = 1.0f;   // 2^k
    const auto climb = [&]() {
        while (level + 1.0f < levels && c - 2.0f * size * std::floor(c / (2.0f * size)) == 0.0f &&
               c + 2.0f * size <= cEnd) {
            level += 1.0f;
            size *= 2.0f;
        }
    };
    bool covered = false;  // a uniform node reached past c_end
    // The node at c on level k: passed when uniform, descended when mixed. True when passed.
    const auto step = [&](glm::vec2 node) {
        if (node.x > beta || node.y <= beta) {
            visit(node.x > beta, c);
            if (c + size > cEnd) {
                covered = true;  // the node holds the rest of the ray
                c = cEnd;
            } else {
                c += size;
            }
            return true;
        }
        level -= 1.0f;  // mixed; level 0 nodes never are (min == max)
        size *= 0.5f;
        return false;
    };
    climb();
    while (result.iterations < maxIterations && c < cEnd) {
        if (waiting >= 7) {
            result.oddRounds += waiting % 2;
            readWaiting();  // no room for an iteration's two edges: the round ends
        }
        ++result.iterations;
        ++result.reads;
        // The texel of the node's parent: the node (a half) and its sibling (the other).
        const float index = std::floor(c / size);
        const bool left = std::fmod(index, 2.0f) == 0.0f;
        const auto node = [&](float i) {
            return minmaxNode(tree, map, row, static_cast<uint32_t>(level),
                              static_cast<uint32_t>(i));
        };
        bool passed = step(node(index));
        if (passed && left && c < cEnd && result.iterations < maxIterations) {
            ++result.iterations;
            ++result.pairedNodes;
            passed = step(node(index + 1.0f));
        }
        if (passed) {
            climb();
        }
    }
    if (waiting >= 7) {
        result.oddRounds += waiting % 2;
        readWaiting();
    }
    const auto meetOne = [&](bool lit, float a) {  // the march's edges, one at a time
        if (lit != (runStart >= 0.0f) && waiting >= 8) {
            readWaiting();
        }
        visit(lit, a);
    };

    // The last column whose centre is not beyond the ray's end. A ray that ends on a lit
    // surface is lit right up to its end, while the light ray through the centre of its end
    // column passes beyond that surface point when x_end is in the column's first half, and
    // is shadowed there: judging the partial column by its own centre then drops up to half
    // a column of light at every lit ray end (a quarter on average), which is most of the
    // light when the lit stretch is short (the eye next to a spot light: -9% of the image).
    const float cLast = end.cLast;
    if (c < cEnd) {
        result.boundHit = true;
        const float q = std::ceil((cEnd + 1.0f - c) / float(fallbackSteps));
        for (uint32_t m = 0; m < fallbackSteps; ++m) {
            const float a = c + float(m) * q;
            if (!(a < xEnd)) {
                break;
            }
            const float column = std::min(a + std::floor(0.5f * q), cLast);
            meetOne(readS(column) > beta, a);
        }
    } else if (!covered && end.partial) {
        ++result.iterations;
        ++result.reads;
        meetOne(readS(cLast) > beta, cEnd);
    }
    readWaiting();
    if (runStart >= 0.0f) {
        onRun(runStart, xEnd);
        ++result.runs;
    }
    return result;
}

}  // namespace vs::minmax
