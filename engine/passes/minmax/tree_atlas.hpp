#pragma once
// Where the levels of the per-row min-max tree sit in the one RG32F texture the traversal
// reads. Every traversal step reads one node; with S and the two ping-pong textures of the
// level passes as three textures, a step paid for three reads whenever the pixels of one
// SIMD group stood on levels of different parity, and on lavapipe that was half the pass.
//
// With W the smallest power of two >= columns, level k >= 1 (node size 2^k) starts at
//   x_k = A - B / 2^k,  y_k = Y
// and level 0 (S, min = max = S) at (0, 0): an origin the shader computes from the node size,
// where a table indexed by the level (a uniform array) costs lavapipe a gather per lane.
//   beside (W <= 2048): A = B = 2W, Y = 0; level 0 fits the same formula. 2W x slices.
//   band   (W = 4096):  A = W, B = 2W, Y = slices; the levels in a second band of rows.
//                       W x 2 slices, so slices <= 2048.
// Level widths follow minmax/minmax_tree_cpu.hpp: width_k = ceil(width_{k-1} / 2) down to 1,
// which is ceil(columns / 2^k) <= W / 2^k: each level fits before the next one starts.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace vs::passes {

struct TreeAtlas {
    std::vector<uint32_t> width;     ///< per level, level 0 = S
    std::vector<glm::uvec2> origin;  ///< per level: texel of node 0 of row 0
    uint32_t atlasWidth = 1, atlasHeight = 1;
    glm::vec3 formula{0.0f};  ///< A, B, Y of the origin of levels >= 1
};

/// Throws vs::Error naming --columns and --slices when the tree cannot fit a DX9-class texture.
TreeAtlas layoutTreeAtlas(uint32_t columns, uint32_t slices);

}  // namespace vs::passes
