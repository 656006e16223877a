#pragma once
// Where the levels of the per-row min-max tree sit in the one RGBA32F texture the traversal
// reads. Every traversal step reads one texel; with the levels in several textures, a step
// paid for a read of each whenever the pixels of one SIMD group stood on levels of different
// parity, and on lavapipe that was half the pass.
//
// A texel holds the two children of a node: texel n of level k >= 1 is (min, max) of node
// 2n of level k - 1 and (min, max) of node 2n + 1, (minLeft, maxLeft, minRight, maxRight); the
// last texel of a level above an odd width copies its lone child into both halves. Level 1
// holds two columns of S, (S_2n, S_2n, S_2n+1, S_2n+1): S (level 0) has no texels of its own.
// A node's own bounds are the merge of its texel's halves. The walk reads the texel of the
// current node's parent, which gives it the node and its sibling in one read
// (shaders/minmax/scatter.glsl).
//
// With W the smallest power of two >= columns, level k >= 1 (node size 2^k) starts at
//   x_k = A - B / 2^k,  y_k = 0,  A = W, B = 2W
// (x_1 = 0, x_2 = W/2, x_3 = 3W/4, ...): an origin the shader computes from the node size,
// where a table indexed by the level (a uniform array) costs lavapipe a gather per lane.
// Level k has width_k = ceil(columns / 2^k) <= W / 2^k texels (minmax/minmax_tree_cpu.hpp's
// widths), so it ends by x_k + W / 2^k = x_{k+1}: each level fits before the next one starts,
// and the last (one texel) ends by W - 1. The atlas is max(columns, W - 1) x slices: at least
// columns wide, because a spot light's fragment rectify covers columns x slices (it writes T
// of every column there, rectify_pass.cpp). At most 4096 x 4096 for columns, slices <= 4096.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace vs::passes {

struct TreeAtlas {
    uint32_t levels = 1;  ///< of the tree, level 0 (S) included (minmax/minmax_tree_cpu.hpp)
    /// Texels a row of level k >= 1 has (the nodes of level k); width[0] = columns, the nodes
    /// of level 0, which has no texels. Levels 1 .. width.size() - 1 are in the atlas: every
    /// level of the tree above level 0, and level 1 even for one column (which has no level 1:
    /// its texel holds S for the walk's last-column read).
    std::vector<uint32_t> width;
    std::vector<glm::uvec2> origin;  ///< per level k >= 1: texel n = 0 of row 0; origin[0] unused
    uint32_t atlasWidth = 1, atlasHeight = 1;
    glm::vec2 formula{0.0f};  ///< A, B of the origins
};

/// Throws vs::Error naming --columns or --slices when the tree cannot fit a DX9-class texture.
TreeAtlas layoutTreeAtlas(uint32_t columns, uint32_t slices);

}  // namespace vs::passes
