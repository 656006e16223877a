// The pixel of a compute invocation in an 8x8 group. Invocations 8k..8k+7 of the group, which
// lavapipe runs as one 8-lane SIMD batch, take a 4x2 block of pixels rather than a row of 8:
// neighbouring rays in both directions walk more alike (volshadow-walk-stats: 1.10x against
// 1.15x a lane's own walk), and the compute walk measured 6% faster (window_room 222 -> 209
// ms, canopy 295 -> 276 at 512x512; the ray march unchanged).
ivec2 batchTexel() {
    uint lane = gl_LocalInvocationIndex & 7u;
    uint batch = gl_LocalInvocationIndex >> 3u;  // 0..7: a 2 x 4 grid of 4x2 blocks (8x8)
    return ivec2(gl_WorkGroupID.xy * gl_WorkGroupSize.xy) +
           ivec2((batch & 1u) * 4u + (lane & 3u), (batch >> 1u) * 2u + (lane >> 2u));
}
