#version 450
#extension GL_GOOGLE_include_directive : require
// Textured lights (algorithm.md 8): texel (j, i * slices + r) = T(r, j - 1) * integral of
// Gamma_i over column j - 1 (0 at j = 0); its inclusive prefix sums along x (prefix_step)
// are the per-row tables P_i(r, edge j).
#include "common/frame.glsl"
#include "minmax/minmax.glsl"

layout(set = 0, binding = 1) uniform sampler2D lightFactor;  // T: columns x slices
layout(set = 0, binding = 2) uniform sampler2D gammaColumn;  // columns x terms

layout(location = 0) out vec4 term;

void main() {
    float j = floor(gl_FragCoord.x);
    float y = floor(gl_FragCoord.y);
    float i = floor(y / mm.grid.x);
    float r = y - i * mm.grid.x;
    if (j < 0.5) {
        term = vec4(0.0);
        return;
    }
    vec3 t = texel(lightFactor, j - 1.0, r, mm.grid.yx).rgb;
    vec3 gamma = texel(gammaColumn, j - 1.0, i, vec2(mm.grid.y, mm.tables.x)).rgb;
    term = vec4(t * gamma, 0.0);
}
