// The composite writes one image, the one its frame reads: the final radiance,
// final = surface * exp(-sigma_t d) + in-scattering, or the transmittance AOV exp(-sigma_t d)
// alone. Writing both cost a second RGBA32F target every frame that nobody read (colonnade at
// 1024x1024 on lavapipe: 8.2-8.8 ms with it, 7.4-7.6 without).
// Variants: NO_MEDIUM (the surface alone), NO_SCATTER (a medium that only absorbs: no
// in-scattering image), TRANSMITTANCE (the transmittance AOV: no surface, no scattering).
#include "common/frame.glsl"

#if !defined(TRANSMITTANCE)
layout(set = 0, binding = 1) uniform sampler2D surfaceRadiance;
#endif
layout(set = 0, binding = 2) uniform sampler2D surfaceDistanceMap;
#if !defined(NO_MEDIUM) && !defined(NO_SCATTER) && !defined(TRANSMITTANCE)
layout(set = 0, binding = 3) uniform sampler2D scatterRadiance;
#endif

layout(location = 0) out vec4 result;

void main() {
    vec2 uv = gl_FragCoord.xy * frame.imageSize.zw;
#if defined(NO_MEDIUM)
    result = vec4(textureLod(surfaceRadiance, uv, 0.0).rgb, 1.0);
#else
    vec3 direction = cameraRay(gl_FragCoord.xy);
    float len = rayLength(direction, textureLod(surfaceDistanceMap, uv, 0.0).r);
    vec3 transmittance = exp(-frame.sigmaT.rgb * len);
#if defined(TRANSMITTANCE)
    result = vec4(transmittance, 1.0);
#else
    vec3 surface = textureLod(surfaceRadiance, uv, 0.0).rgb * transmittance;
#if defined(NO_SCATTER)
    result = vec4(surface, 1.0);
#else
    result = vec4(surface + textureLod(scatterRadiance, uv, 0.0).rgb, 1.0);
#endif
#endif
#endif
}
