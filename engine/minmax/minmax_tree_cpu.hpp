#pragma once
// The 1D min-max mipmap of each row of the rectified map (algorithm.md section 6).
//
// Level 0 is the rectified map S itself (min = max = S). Level k >= 1 has
// width_k = ceil(width_{k-1} / 2) nodes; node n holds (min, max) over the children 2n and
// 2n + 1 of level k - 1, and when the level below has an odd width its last node has one
// child only and copies it (the missing child is neutral). Levels go on until width 1, so a
// node (k, n) covers columns [n 2^k, min((n + 1) 2^k, columns)).
//
// Layout: levels 1.. are packed side by side in one RG32F atlas of height slices; level k
// occupies x in [offset_k, offset_k + width_k), offset_1 = 0, offset_{k+1} = offset_k +
// width_k; R = min, G = max. The atlas is at most 4095 wide for columns <= 4095. (A GPU pass
// writing level k cannot read the same texture: ping-pong two atlases of this layout and merge,
// or read level k from atlas k mod 2.)

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "minmax/rectify_cpu.hpp"

namespace vs::minmax {

struct MinmaxTree {
    uint32_t slices = 0, columns = 0;
    uint32_t levels = 0;           ///< including level 0: the smallest L with width_{L-1} = 1
    std::vector<uint32_t> width;   ///< per level
    std::vector<uint32_t> offset;  ///< per level, into the atlas (level 0: unused, 0)
    uint32_t atlasWidth = 0;       ///< at least 1
    std::vector<float> atlas;      ///< slices x atlasWidth x (min, max)
};

MinmaxTree buildMinmaxTree(const RectifiedMap& map);

/// (min, max) of node n of level k in `row` (level 0 reads S).
glm::vec2 minmaxNode(const MinmaxTree& tree, const RectifiedMap& map, uint32_t row, uint32_t level,
                     uint32_t node);

}  // namespace vs::minmax
