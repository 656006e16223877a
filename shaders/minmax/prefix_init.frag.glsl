#version 450
#extension GL_GOOGLE_include_directive : require
// Textured lights (algorithm.md 8): texel (j, (c * groups + g) * slices + r) holds, in its four
// lanes, T_c(r, j - 1) times the integral of Gamma_i over column j - 1 for the terms
// i = 4g .. 4g+3 (0 at j = 0); its inclusive prefix sums along x (prefix_step) are the per-row
// tables P_i(r, edge j). Layout: engine/passes/minmax/gpu_tables.hpp.
#include "common/frame.glsl"
#include "minmax/minmax.glsl"

layout(set = 0, binding = 1) uniform sampler2D lightFactor;  // T, in the tree atlas layout
layout(set = 0, binding = 2) uniform sampler2D gammaColumn;  // columns x kernel lane groups

layout(location = 0) out vec4 term;

void main() {
    float j = floor(gl_FragCoord.x);
    float y = floor(gl_FragCoord.y);
    float lane = floor(y / mm.grid.x);
    float r = y - lane * mm.grid.x;
    float c = floor(lane / mm.lanes.x);
    float g = lane - c * mm.lanes.x;
    if (j < 0.5) {
        term = vec4(0.0);
        return;
    }
    vec3 t = texel(lightFactor, j - 1.0, r, vec2(mm.tree.y, mm.lanes.w)).rgb;
    float kernelLane = (mm.lanes.z > 1.5 ? c * mm.lanes.x : 0.0) + g;
    vec4 gamma =
        texel(gammaColumn, j - 1.0, kernelLane, vec2(mm.grid.y, mm.lanes.z * mm.lanes.x));
    term = t[int(c)] * gamma;
}
