// The composite into the host's colour target by fixed-function blending, in two draws:
// colour *= transmittance (blend ZERO, SRC_COLOR), then colour += in-scattering (ONE, ONE).
// NO_SCATTER (sigma_s = 0): the first draw only.
#include "host/host_output_inputs.glsl"

layout(location = 0) out vec4 colour;

void main() {
    vec2 pixel = hostPixel();
    vec2 uv = pixel * frame.imageSize.zw;
#if defined(NO_SCATTER)
    bool transmittance = true;
#else
    bool transmittance = host.mode.y > 0.5;
#endif
    if (transmittance) {
        float len = rayLength(cameraRay(pixel), textureLod(surfaceDistanceMap, uv, 0.0).r);
        colour = vec4(exp(-frame.sigmaT.rgb * len), 1.0);
    }
#if !defined(NO_SCATTER)
    else {
        colour = vec4(textureLod(scatterRadiance, uv, 0.0).rgb, 0.0);
    }
#endif
}
