// The per-row prefix sums in blocks (fragment form; engine/passes/minmax/prefix_passes.cpp):
// what "prefix block sums" and "prefix within blocks" share, the terms and the block size.
#include "common/fields.glsl"
#include "minmax/minmax_push_constants.glsl.h"

layout(set = 0, binding = 0) uniform sampler2D terms;
layout(push_constant) uniform Blocks {
    VS_PREFIX_BLOCK_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} blocks;

layout(location = 0) out vec4 sum;

vec4 termAt(float x, float row) {
    return textureLod(terms, (vec2(x, row) + 0.5) / blocks.size.xy, 0.0);
}
