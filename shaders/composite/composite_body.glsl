// final = surface * transmittance + in-scattering, and the transmittance AOV exp(-sigma_t d).
// Variants: NO_MEDIUM (the surface alone), NO_SCATTER (a medium that only absorbs: no
// in-scattering image).
#include "common/frame.glsl"

layout(set = 0, binding = 1) uniform sampler2D surfaceRadiance;
layout(set = 0, binding = 2) uniform sampler2D surfaceDistanceMap;
#if !defined(NO_MEDIUM) && !defined(NO_SCATTER)
layout(set = 0, binding = 3) uniform sampler2D scatterRadiance;
#endif

layout(location = 0) out vec4 finalRadiance;
layout(location = 1) out vec4 transmittanceOut;

void main() {
    vec2 uv = gl_FragCoord.xy * frame.imageSize.zw;
    vec3 surface = textureLod(surfaceRadiance, uv, 0.0).rgb;
#if defined(NO_MEDIUM)
    finalRadiance = vec4(surface, 1.0);
    transmittanceOut = vec4(1.0);
#else
    vec3 direction = cameraRay(gl_FragCoord.xy);
    float len = rayLength(direction, textureLod(surfaceDistanceMap, uv, 0.0).r);
    vec3 transmittance = exp(-frame.sigmaT.rgb * len);
#if defined(NO_SCATTER)
    finalRadiance = vec4(surface * transmittance, 1.0);
#else
    finalRadiance = vec4(surface * transmittance + textureLod(scatterRadiance, uv, 0.0).rgb, 1.0);
#endif
    transmittanceOut = vec4(transmittance, 1.0);
#endif
}
