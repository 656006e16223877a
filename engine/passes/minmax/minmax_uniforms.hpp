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
    struct Padded {
        float value;
        float pad[3];
    } levelOffset[16];  // std140 gives each array element a 16-byte stride
};
static_assert(sizeof(MinmaxUniforms) == 7 * 16 + 16 * 16, "must match shaders/minmax/minmax.glsl");

}  // namespace vs::passes
