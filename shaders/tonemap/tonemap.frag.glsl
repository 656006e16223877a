#version 450
#extension GL_GOOGLE_include_directive : require
// Display encoding of the final radiance (common/display_encode.glsl).
#include "common/display_encode.glsl"
#include "common/fields.glsl"
#include "tonemap/tone_params.glsl.h"

layout(set = 0, binding = 0) uniform sampler2D radiance;
layout(push_constant) uniform ToneParams {
    VS_TONE_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} params;

layout(location = 0) out vec4 display;

void main() {
    vec3 c = textureLod(radiance, gl_FragCoord.xy / params.size, 0.0).rgb;
    display = vec4(displayEncode(c.r, params.exposure), displayEncode(c.g, params.exposure),
                   displayEncode(c.b, params.exposure), 1.0);
}
