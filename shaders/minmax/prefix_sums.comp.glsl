#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of the per-row prefix sums (spot lights, algorithm.md 8): one workgroup per
// table row computes the terms of minmax/prefix_term.glsl and their inclusive prefix sums
// along the row with a workgroup scan, instead of the fragment form's init pass and
// ceil(log8(width)) log-step passes: each invocation stores the terms of a contiguous chunk
// and sums them, one invocation scans the 64 chunk totals in workgroup memory, and each
// invocation adds what lies left of its chunk to its terms. Two barriers a row: on lavapipe a
// barrier costs a workgroup a switch through every invocation, so a Hillis-Steele scan over
// 256 invocations (16 barriers) measured 3x slower than this. Writes the same table as the
// fragment form's last step.
#include "common/frame.glsl"
#include "minmax/minmax.glsl"
#include "minmax/prefix_term.glsl"

const uint kThreads = 64;
layout(local_size_x = 64) in;
layout(set = 0, binding = 6, rgba32f) uniform image2D prefixImage;

shared vec4 totals[kThreads];

void main() {
    uint row = gl_WorkGroupID.x;
    uint width = uint(mm.prefixWidth);  // C + 1 texels
    uint thread = gl_LocalInvocationID.x;
    uint chunk = (width + kThreads - 1u) / kThreads;
    uint first = thread * chunk;
    uint last = min(first + chunk, width);
    vec4 sum = vec4(0.0);
    for (uint j = first; j < last; ++j) {
        vec4 term = prefixTerm(float(j), float(row));
        imageStore(prefixImage, ivec2(j, row), term);  // read back below, by this invocation
        sum += term;
    }
    totals[thread] = sum;
    barrier();
    if (thread == 0u) {  // exclusive scan of the chunk totals
        vec4 running = vec4(0.0);
        for (uint t = 0u; t < kThreads; ++t) {
            vec4 total = totals[t];
            totals[t] = running;
            running += total;
        }
    }
    barrier();
    vec4 running = totals[thread];  // everything left of this chunk
    for (uint j = first; j < last; ++j) {
        running += imageLoad(prefixImage, ivec2(j, row));
        imageStore(prefixImage, ivec2(j, row), running);
    }
}
