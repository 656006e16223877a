#version 450
#extension GL_GOOGLE_include_directive : require
// The per-row prefix sums in blocks, last pass: texel j of block b = floor(j / B) holds the
// scanned sum of the blocks before b plus the terms of its own block up to and including j.
// Each texel reads (j mod B) + 2 texels, against 8 for each of four radix-8 log steps over the
// whole table.
#include "minmax/prefix_blocks.glsl"

layout(set = 0, binding = 1) uniform sampler2D blockSums;  // inclusive prefix sums of blocks

void main() {
    vec2 at = floor(gl_FragCoord.xy);
    float block = floor(at.x / blocks.size.z);
    float first = block * blocks.size.z;
    vec4 value = vec4(0.0);
    if (block > 0.5) {
        vec2 blockTable = vec2(blocks.size.w, blocks.size.y);
        value = textureLod(blockSums, (vec2(block - 1.0, at.y) + 0.5) / blockTable, 0.0);
    }
    for (int m = 0; m < VS_PREFIX_MAX_BLOCK; ++m) {
        float x = first + float(m);
        if (x > at.x) {
            break;
        }
        value += termAt(x, at.y);
    }
    sum = value;
}
