#version 450
#extension GL_GOOGLE_include_directive : require
// The terms of the per-row prefix sums (minmax/prefix_term.glsl), one texel each; the
// log-step passes (prefix_step.frag) sum them.
#include "common/frame.glsl"
#include "minmax/minmax.glsl"
#include "minmax/prefix_term.glsl"

layout(location = 0) out vec4 term;

void main() {
    term = prefixTerm(floor(gl_FragCoord.x), floor(gl_FragCoord.y));
}
