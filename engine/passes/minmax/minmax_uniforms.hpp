#pragma once
// The C++ side of the Minmax uniform block (shaders/minmax/minmax.glsl), std140.

#include <glm/glm.hpp>

namespace vs::passes {

struct MinmaxUniforms {
    glm::vec4 l;       // xyz: unit eye -> light; w = D
    glm::vec4 u1;      // xyz; w = alphaStart
    glm::vec4 u2;      // xyz; w = alphaSpan
    glm::vec4 grid;    // slices, columns, columnWidth, fullCircle
    glm::vec4 tables;  // terms, betaStart, betaEnd, betaTableSize
    glm::vec4 march;  // epipoleAngle, short-ray threshold (< 0: none), maxIterations, fallbackSteps
    glm::vec4 tree;   // levels, atlasWidth, directional, textured
    glm::vec4 lanes;  // groups, sumChannels, kernelChannels, atlasHeight (gpu_tables.hpp)
    glm::vec4 scale;  // rgb: multiplies the sums (sigma_s I0 for a shared kernel, else 1)
    glm::vec4 treeLayout;    // A, B, Y: level k >= 1 starts at (A - B / 2^k, Y) (tree_atlas.hpp)
    glm::vec4 tail;          // threshold in gamma (0: none), sigma_t max, attenuation change
                             // (scattering_tables.hpp)
    glm::vec4 prefix;        // stride k (columns a texel of the per-row P), its width C + 1
    glm::vec4 inverseAtlas;  // 1 / atlasWidth, 1 / atlasHeight
};
static_assert(sizeof(MinmaxUniforms) == 13 * 16, "must match shaders/minmax/minmax.glsl");

}  // namespace vs::passes
