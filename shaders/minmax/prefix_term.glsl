// Textured lights (algorithm.md 8): texel (j, (c * groups + g) * slices + r) of the per-row
// table holds, in its four lanes, the sum over the k columns m of texel j - 1 of T_c(r, m)
// times the integral of Gamma_i over column m, for the terms i = 4g .. 4g+3 (0 at j = 0); its
// inclusive prefix sums along x are the per-row tables P_i(r, edge j k). k = 1, or 4 for a
// spot light's falloff alone (kFalloffStride). Layout: engine/passes/minmax/gpu_tables.hpp.
// Shared by both forms: prefix_init.frag (then log-step passes, prefix_step.frag) and
// prefix_sums.comp (a workgroup scan per row). Include after minmax/minmax.glsl.

layout(set = 0, binding = 1) uniform sampler2D lightFactor;  // T, in the tree atlas layout
layout(set = 0, binding = 2) uniform sampler2D gammaColumn;  // columns x kernel lane groups

const int kMaxStride = 8;

vec4 prefixTerm(float j, float y) {
    float lane = floor(y / mm.slices);
    float r = y - lane * mm.slices;
    float c = floor(lane / mm.groups);
    float g = lane - c * mm.groups;
    vec4 term = vec4(0.0);
    if (j < 0.5) {
        return term;
    }
    // Texel j >= 1 sums the columns [(j - 1) k, min(j k, columns)) (k = mm.prefixStride).
    float kernelLane = (mm.kernelChannels > 1.5 ? c * mm.groups : 0.0) + g;
    for (int m = 0; m < kMaxStride; ++m) {
        float column = (j - 1.0) * mm.prefixStride + float(m);
        if (float(m) >= mm.prefixStride || column >= mm.columns) {
            break;
        }
        vec3 t = texel(lightFactor, column, r, vec2(mm.atlasWidth, mm.atlasHeight)).rgb;
        vec4 gamma =
            texel(gammaColumn, column, kernelLane, vec2(mm.columns, mm.kernelChannels * mm.groups));
        term += t[int(c)] * gamma;
    }
    return term;
}
