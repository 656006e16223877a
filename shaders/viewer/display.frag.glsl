#version 450
#extension GL_GOOGLE_include_directive : require
// The viewer's picture from a host's images (tools/viewer/display_pass.hpp): the chosen AOV,
// final = surface * transmittance + scatter as a host composites it, encoded for display with
// the tone curve of `volshadow render` PNGs, or kept linear for the EXR of a saved frame.
#include "common/display_encode.glsl"
#include "common/fields.glsl"
#include "viewer/display_params.glsl.h"

layout(set = 0, binding = 0) uniform sampler2D surfaceRadiance;
layout(set = 0, binding = 1) uniform sampler2D scatterRadiance;  // alpha: the min-max status
layout(set = 0, binding = 2) uniform sampler2D transmittance;
layout(push_constant) uniform DisplayParams {
    VS_DISPLAY_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} params;

layout(location = 0) out vec4 display;

// Which way min-max computed a pixel (OutputDesc::statusInScatterAlpha): traversed (1) green,
// traversal bound hit and finished by a march (2) red, ray-marched near the epipole (0) blue.
vec3 statusColour(float status) {
    if (status > 1.5) {
        return vec3(1.0, 0.1, 0.1);
    }
    if (status > 0.5) {
        return vec3(0.1, 0.8, 0.2);
    }
    return vec3(0.15, 0.3, 1.0);
}

void main() {
    vec2 uv = gl_FragCoord.xy / params.size;
    vec4 scatter = textureLod(scatterRadiance, uv, 0.0);
    vec3 t = textureLod(transmittance, uv, 0.0).rgb;
    int aov = int(params.aov + 0.5);
    vec3 c;
    if (aov == 0) {
        c = textureLod(surfaceRadiance, uv, 0.0).rgb * t + scatter.rgb;
    } else if (aov == 1) {
        c = scatter.rgb;
    } else if (aov == 2) {
        c = t;
    } else {
        // Colours shown as they are, dimmed by the final image's brightness so the scene's
        // shapes stay readable.
        vec3 final = textureLod(surfaceRadiance, uv, 0.0).rgb * t + scatter.rgb;
        float light = displayEncode(dot(final, vec3(0.2126, 0.7152, 0.0722)), params.exposure);
        display = vec4(statusColour(scatter.a) * (0.35 + 0.65 * light), 1.0);
        return;
    }
    if (params.encode > 0.5) {
        c = vec3(displayEncode(c.r, params.exposure), displayEncode(c.g, params.exposure),
                 displayEncode(c.b, params.exposure));
    }
    display = vec4(c, 1.0);
}
