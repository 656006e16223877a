#include "minmax/minmax_tree_cpu.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace vs::minmax {

MinmaxTree buildMinmaxTree(const RectifiedMap& map) {
    if (map.columns == 0 || map.s.size() != size_t{map.slices} * map.columns) {
        fail("buildMinmaxTree: {} texels for {} x {}", map.s.size(), map.columns, map.slices);
    }
    MinmaxTree tree;
    tree.slices = map.slices;
    tree.columns = map.columns;
    tree.width.push_back(map.columns);
    tree.offset.push_back(0);
    uint32_t total = 0;
    while (tree.width.back() > 1) {
        tree.offset.push_back(total);
        tree.width.push_back((tree.width.back() + 1) / 2);
        total += tree.width.back();
    }
    tree.levels = static_cast<uint32_t>(tree.width.size());
    tree.atlasWidth = std::max(total, 1u);
    tree.atlas.assign(size_t{2} * tree.atlasWidth * tree.slices, 0.0f);
    for (uint32_t r = 0; r < tree.slices; ++r) {
        float* row = tree.atlas.data() + size_t{2} * tree.atlasWidth * r;
        for (uint32_t k = 1; k < tree.levels; ++k) {
            for (uint32_t n = 0; n < tree.width[k]; ++n) {
                const uint32_t left = 2 * n;
                // The last node of a level above an odd width has no right child: it copies
                // the left one, so min and max stay those of the columns it covers.
                const uint32_t right = std::min(left + 1, tree.width[k - 1] - 1);
                const glm::vec2 a = minmaxNode(tree, map, r, k - 1, left);
                const glm::vec2 b = minmaxNode(tree, map, r, k - 1, right);
                float* out = row + size_t{2} * (tree.offset[k] + n);
                out[0] = std::min(a.x, b.x);
                out[1] = std::max(a.y, b.y);
            }
        }
    }
    return tree;
}

glm::vec2 minmaxNode(const MinmaxTree& tree, const RectifiedMap& map, uint32_t row, uint32_t level,
                     uint32_t node) {
    if (level == 0) {
        const float s = map.s[size_t{row} * map.columns + node];
        return {s, s};
    }
    const float* p =
        tree.atlas.data() + size_t{2} * (size_t{tree.atlasWidth} * row + tree.offset[level] + node);
    return {p[0], p[1]};
}

}  // namespace vs::minmax
