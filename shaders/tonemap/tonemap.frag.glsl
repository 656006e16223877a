#version 450
#extension GL_GOOGLE_include_directive : require
// Display encoding of the final radiance: exposure, Reinhard x/(1+x) per channel, sRGB. The
// same curve as engine/image/tonemap.cpp (the CPU PNG path), so both give the same codes.

layout(set = 0, binding = 0) uniform sampler2D radiance;
layout(push_constant) uniform ToneParams {
    vec2 size;
    float exposure;
} params;

layout(location = 0) out vec4 display;

float encode(float linear) {
    // Negative, zero and NaN (all comparisons false) go to black.
    if (!(linear > 0.0)) {
        return 0.0;
    }
    float v = linear * params.exposure;
    float tone = v / (1.0 + v);
    if (isinf(v)) {
        tone = 1.0;
    }
    if (tone <= 0.0031308) {
        return 12.92 * tone;
    }
    return min(1.055 * pow(tone, 1.0 / 2.4) - 0.055, 1.0);
}

void main() {
    vec3 c = textureLod(radiance, gl_FragCoord.xy / params.size, 0.0).rgb;
    display = vec4(encode(c.r), encode(c.g), encode(c.b), 1.0);
}
