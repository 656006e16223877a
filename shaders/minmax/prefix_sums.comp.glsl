#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of the per-row prefix sums (spot lights, algorithm.md 8): one workgroup per
// table row computes the terms of minmax/prefix_term.glsl and their inclusive prefix sums
// along the row with a workgroup scan (each thread sums a contiguous chunk, a Hillis-Steele
// scan in workgroup memory over the chunk totals, then each chunk adds what lies left of
// it), instead of the fragment form's init pass and ceil(log8(width)) log-step passes. Writes
// the same table as the fragment form's last step.
#include "common/frame.glsl"
#include "minmax/minmax.glsl"
#include "minmax/prefix_term.glsl"

const uint kThreads = 256;
const uint kMaxChunk = 16;  // width <= 4096 = kThreads * kMaxChunk
layout(local_size_x = 256) in;
layout(set = 0, binding = 6, rgba32f) uniform writeonly image2D prefixImage;

shared vec4 totals[kThreads];

void main() {
    uint row = gl_WorkGroupID.x;
    uint width = uint(mm.prefix.y);  // C + 1 texels
    uint thread = gl_LocalInvocationID.x;
    uint chunk = (width + kThreads - 1u) / kThreads;
    uint first = thread * chunk;
    vec4 terms[kMaxChunk];
    vec4 sum = vec4(0.0);
    for (uint i = 0u; i < kMaxChunk; ++i) {
        uint j = first + i;
        terms[i] = i < chunk && j < width ? prefixTerm(float(j), float(row)) : vec4(0.0);
        sum += terms[i];
    }
    totals[thread] = sum;
    barrier();
    for (uint reach = 1u; reach < kThreads; reach *= 2u) {
        vec4 left = thread >= reach ? totals[thread - reach] : vec4(0.0);
        barrier();
        totals[thread] += left;
        barrier();
    }
    vec4 running = thread > 0u ? totals[thread - 1u] : vec4(0.0);  // everything left of it
    for (uint i = 0u; i < kMaxChunk; ++i) {
        uint j = first + i;
        if (i >= chunk || j >= width) {
            break;
        }
        running += terms[i];
        imageStore(prefixImage, ivec2(j, row), running);
    }
}
