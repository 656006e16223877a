#include "passes/minmax/tree_atlas.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "dx9/profile.hpp"

namespace vs::passes {

TreeAtlas layoutTreeAtlas(uint32_t columns, uint32_t slices) {
    if (columns == 0 || slices == 0 || columns > dx9::kMaxImageSide) {
        fail("layoutTreeAtlas: {} columns x {} slices", columns, slices);
    }
    TreeAtlas a;
    a.width = {columns};
    while (a.width.back() > 1) {
        a.width.push_back((a.width.back() + 1) / 2);
    }
    uint32_t w = 1;
    while (w < columns) {
        w *= 2;
    }
    const bool beside = 2 * w <= dx9::kMaxImageSide;
    a.formula = beside ? glm::vec3(2.0f * float(w), 2.0f * float(w), 0.0f)
                       : glm::vec3(float(w), 2.0f * float(w), float(slices));
    a.atlasHeight = beside ? slices : 2 * slices;
    if (a.atlasHeight > dx9::kMaxImageSide) {
        failField("minmax.columns", columns,
                  "with minmax.slices = {} the min-max tree needs a {} x {} texture, above the {} "
                  "a DX9-class texture allows; lower minmax.columns to 2048 or minmax.slices to "
                  "2048",
                  slices, w, a.atlasHeight, dx9::kMaxImageSide);
    }
    a.origin.assign(a.width.size(), glm::uvec2(0));
    a.atlasWidth = columns;
    for (size_t k = 1; k < a.width.size(); ++k) {
        const uint32_t size = 1u << k;
        a.origin[k] =
            glm::uvec2(uint32_t(a.formula.x) - uint32_t(a.formula.y) / size, uint32_t(a.formula.z));
        a.atlasWidth = std::max(a.atlasWidth, a.origin[k].x + a.width[k]);
    }
    return a;
}

}  // namespace vs::passes
