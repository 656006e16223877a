#version 450
#extension GL_GOOGLE_include_directive : require
// The per-row prefix sums in blocks, first pass: texel b holds the sum of the terms
// [b B, (b + 1) B) of its row (B = blocks.size.z). The log-step passes (prefix_step.frag) then
// scan this narrow table, and prefix_within_blocks.frag adds each texel's own block.
#include "minmax/prefix_blocks.glsl"

void main() {
    vec2 at = floor(gl_FragCoord.xy);
    float first = at.x * blocks.size.z;
    vec4 value = vec4(0.0);
    for (int m = 0; m < VS_PREFIX_MAX_BLOCK; ++m) {
        float x = first + float(m);
        if (float(m) >= blocks.size.z || x >= blocks.size.x) {
            break;
        }
        value += termAt(x, at.y);
    }
    sum = value;
}
