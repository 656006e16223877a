#version 450
#extension GL_GOOGLE_include_directive : require
// One level k >= 2 of the per-row min-max mipmap (algorithm.md 6), in texels holding a node's
// two children (engine/passes/minmax/tree_atlas.hpp): texel n of level k holds nodes 2n and
// 2n+1 of level k-1, each the merge of its own texel of level k-1; the last texel above an
// odd width copies its lone child into both halves. Rendered into the level's rectangle of its
// texture (the scissor); both ping-pong textures share the tree atlas layout.
#include "common/fields.glsl"
#include "minmax/minmax_push_constants.glsl.h"
#include "minmax/tree_node.glsl"

layout(set = 0, binding = 0) uniform sampler2D previous;  // holds level k-1
layout(push_constant) uniform Level {
    VS_MINMAX_LEVEL_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} level;

layout(location = 0) out vec4 children;

// Node m of level k-1: the merge of its texel's halves.
vec2 child(float m, float row) {
    vec2 at = level.source.xy + vec2(m, row);
    return nodeOf(textureLod(previous, (at + 0.5) / level.target.zw, 0.0));
}

void main() {
    float n = floor(gl_FragCoord.x) - level.target.x;
    float row = floor(gl_FragCoord.y) - level.target.y;
    vec2 left = child(2.0 * n, row);
    vec2 right = 2.0 * n + 1.0 < level.source.z ? child(2.0 * n + 1.0, row) : left;
    children = vec4(left, right);
}
