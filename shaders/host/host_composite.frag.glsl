#version 450
#extension GL_GOOGLE_include_directive : require
// The composite into the host's colour target by fixed-function blending, in two draws:
// colour *= transmittance (blend ZERO, SRC_COLOR), then colour += in-scattering (ONE, ONE).
#include "common/frame.glsl"
#include "host/host_params.glsl"

layout(set = 0, binding = 3) uniform sampler2D surfaceDistanceMap;
layout(set = 0, binding = 4) uniform sampler2D scatterRadiance;
layout(push_constant) uniform Push {
    HostOutputParams host;
};

layout(location = 0) out vec4 colour;

void main() {
    vec2 pixel = gl_FragCoord.xy;
    if (host.mode.x > 0.5) {
        pixel.y = frame.imageSize.y - pixel.y;
    }
    vec2 uv = pixel * frame.imageSize.zw;
    if (host.mode.y > 0.5) {
        float len = rayLength(cameraRay(pixel), textureLod(surfaceDistanceMap, uv, 0.0).r);
        colour = vec4(exp(-frame.sigmaT.rgb * len), 1.0);
    } else {
        colour = vec4(textureLod(scatterRadiance, uv, 0.0).rgb, 0.0);
    }
}
