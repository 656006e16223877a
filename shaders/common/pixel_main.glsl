// The entry point of a per-pixel scattering pass (min-max, ray march) in either form,
// included last:
// PIXEL_VALUE(pixel) is the pass's RGBA32F value at the pixel centre `pixel` (frame.glsl
// convention). The fragment form writes it to colour attachment 0; the compute form
// (COMPUTE_FORM) stores it from 8x8 groups into `scatterImage`; the 8x8 is in the layout
// below only (the dispatch reads it back by reflection).
#if defined(COMPUTE_FORM)
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 6, rgba32f) uniform writeonly image2D scatterImage;

void main() {
    // Invocations 8k..8k+7 of the group, which lavapipe runs as one 8-lane SIMD batch, take a
    // 4x2 block of pixels rather than a row of 8: neighbouring rays in both directions walk
    // more alike (volshadow-walk-stats: 1.10x against 1.15x a lane's own walk), and the
    // compute walk measured 6% faster (window_room 222 -> 209 ms, canopy 295 -> 276 at
    // 512x512; the ray march unchanged).
    uint lane = gl_LocalInvocationIndex & 7u;
    uint batch = gl_LocalInvocationIndex >> 3u;  // 0..7: a 2 x 4 grid of 4x2 blocks (8x8)
    ivec2 texel = ivec2(gl_WorkGroupID.xy * gl_WorkGroupSize.xy) +
                  ivec2((batch & 1u) * 4u + (lane & 3u), (batch >> 1u) * 2u + (lane >> 2u));
    if (any(greaterThanEqual(vec2(texel), frame.imageSize.xy))) {
        return;
    }
    imageStore(scatterImage, texel, PIXEL_VALUE(vec2(texel) + 0.5));
}
#else
layout(location = 0) out vec4 scatter;

void main() {
    scatter = PIXEL_VALUE(gl_FragCoord.xy);
}
#endif
