#version 450
#extension GL_GOOGLE_include_directive : require
// One level of the per-row min-max mipmap (algorithm.md 6): node n of level k holds the min
// and max of children 2n and 2n+1 of level k-1; the last node of an odd-width level copies
// its lone child. Rendered into the level's rectangle of its texture (the scissor); both
// ping-pong textures share the tree atlas layout (engine/passes/minmax/tree_atlas.hpp).
#include "common/fields.glsl"
#include "minmax/minmax_push_constants.glsl.h"
#include "minmax/tree_node.glsl"

layout(set = 0, binding = 0) uniform sampler2D previous;  // holds level k-1
layout(push_constant) uniform Level {
    VS_MINMAX_LEVEL_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} level;

layout(location = 0) out vec2 minMax;

vec2 child(float n, float row) {
    vec2 at = level.source.xy + vec2(n, row);
    return textureLod(previous, (at + 0.5) / level.target.zw, 0.0).rg;
}

void main() {
    float n = floor(gl_FragCoord.x) - level.target.x;
    float row = floor(gl_FragCoord.y) - level.target.y;
    vec2 left = child(2.0 * n, row);
    vec2 right = 2.0 * n + 1.0 < level.source.z ? child(2.0 * n + 1.0, row) : left;
    minMax = mergeNodes(left, right);
}
