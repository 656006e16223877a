// The entry point of a per-pixel scattering pass (min-max, ray march) in either form,
// included last:
// PIXEL_VALUE(pixel) is the pass's RGBA32F value at the pixel centre `pixel` (frame.glsl
// convention), over an image of PIXEL_EXTENT pixels (the frame's image unless defined). The
// fragment form writes it to colour attachment 0; the compute form (COMPUTE_FORM) stores it
// from 8x8 groups into `scatterImage`; the 8x8 is in the layout below only (the dispatch reads
// it back by reflection).
#if !defined(PIXEL_EXTENT)
#define PIXEL_EXTENT frame.imageSize.xy
#endif
#if defined(COMPUTE_FORM)
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 6, rgba32f) uniform writeonly image2D scatterImage;

#include "common/pixel_batches.glsl"

void main() {
    ivec2 texel = batchTexel();
    if (any(greaterThanEqual(vec2(texel), PIXEL_EXTENT))) {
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
