#include "passes/minmax/tree_atlas.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "dx9/profile.hpp"

namespace vs::passes {

TreeAtlas layoutTreeAtlas(uint32_t columns, uint32_t slices) {
    if (columns == 0 || slices == 0 || columns > dx9::kMaxImageSide) {
        fail("layoutTreeAtlas: {} columns x {} slices", columns, slices);
    }
    if (slices > dx9::kMaxImageSide) {
        failField("minmax.slices", slices,
                  "the min-max tree needs a texture of {} rows, above the {} a DX9-class texture "
                  "allows",
                  slices, dx9::kMaxImageSide);
    }
    TreeAtlas a;
    a.width = {columns};
    while (a.width.back() > 1 || a.width.size() < 2) {
        a.width.push_back((a.width.back() + 1) / 2);
    }
    a.levels = columns == 1 ? 1 : uint32_t(a.width.size());
    uint32_t w = 1;
    while (w < columns) {
        w *= 2;
    }
    a.formula = glm::vec2(float(w), 2.0f * float(w));
    a.atlasHeight = slices;
    a.origin.assign(a.width.size(), glm::uvec2(0));
    a.atlasWidth = columns;
    for (size_t k = 1; k < a.width.size(); ++k) {
        const uint32_t size = 1u << k;
        a.origin[k] = glm::uvec2(w - 2 * w / size, 0);
        a.atlasWidth = std::max(a.atlasWidth, a.origin[k].x + a.width[k]);
    }
    return a;
}

}  // namespace vs::passes
