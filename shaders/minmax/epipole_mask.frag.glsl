#version 450
#extension GL_GOOGLE_include_directive : require
// "epipole mask": marks the pixels that the epipole march runs on (marchedPixel), for its
// depth test (common/pixel_mask.glsl). It has no colour output.
#include "common/frame.glsl"
#include "common/pixel_mask.glsl"
#include "minmax/minmax.glsl"

void main() {
    gl_FragDepth = marchedPixel(cameraRay(gl_FragCoord.xy)) ? kPixelRuns : kPixelSkipped;
}
