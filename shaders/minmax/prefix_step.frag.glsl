#version 450
#extension GL_GOOGLE_include_directive : require
// One log-step pass of the per-row prefix sums, radix r: out(j) = sum over m < r with
// j - m k >= 0 of in(j - m k), k = r^s in pass s. After ceil(log_r(columns)) passes each
// texel holds the sum of itself and everything to its left. Radix 2 is Hillis-Steele; a
// larger radix trades passes (each one writes the whole table) for reads.
#include "common/fields.glsl"
#include "minmax/minmax_push_constants.glsl.h"

layout(set = 0, binding = 0) uniform sampler2D partial;
layout(push_constant) uniform Step {
    VS_PREFIX_STEP_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} step;

layout(location = 0) out vec4 sum;

const int kMaxRadix = 16;

void main() {
    vec2 at = floor(gl_FragCoord.xy);
    vec4 value = vec4(0.0);
    for (int m = 0; m < kMaxRadix; ++m) {
        float x = at.x - float(m) * step.size.z;
        if (float(m) >= step.size.w || x < 0.0) {
            break;
        }
        value += textureLod(partial, (vec2(x, at.y) + 0.5) / step.size.xy, 0.0);
    }
    sum = value;
}
