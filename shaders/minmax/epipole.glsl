// Near the epipole the min-max tables do not hold (1 / sin beta, short spans): these pixels
// are ray-marched (algorithm.md 9) into the scatter image the min-max pass wrote; every
// other pixel keeps its min-max value.
#include "raymarch/raymarch.glsl"
#include "minmax/minmax.glsl"

// Both forms run over the marched pixels' rectangle alone (minmax::marchedPixelBounds): the
// fragment form by a scissor, the compute form by a dispatch of its size from mm.marchOrigin.
// The compute form (COMPUTE_FORM) stores the marched pixels only, from 8x8 groups.
#if defined(COMPUTE_FORM)
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 6, rgba32f) uniform writeonly image2D scatterImage;

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy) + ivec2(mm.marchOrigin);
    vec2 pixel = vec2(texel) + 0.5;
    if (any(greaterThanEqual(vec2(texel), frame.imageSize.xy)) || !marchedPixel(cameraRay(pixel))) {
        return;
    }
    imageStore(scatterImage, texel, vec4(marchEpipolePixel(pixel), 0.0));
}
#else
// The fragment form runs only where the "epipole mask" pass marked its depth (a depth test,
// common/pixel_mask.glsl). It discarded the other pixels before, and on lavapipe a discarded
// lane marches on to the loop's end: window_room's pass took 350 ms at 512x512, for 1% of
// the pixels (and its GPU timestamps showed 11 ms; the frame's wall time showed the rest).
layout(location = 0) out vec4 scatter;

void main() {
    scatter = vec4(marchEpipolePixel(gl_FragCoord.xy), 0.0);
}
#endif
