#version 450
// Ray marching through a volume stored as 16 slices, the DX9 way: exactly 16 textures (the
// limit), a fixed-bound loop, integer counters compared and multiplied, and sizes passed as
// uniforms instead of textureSize.
layout(set = 0, binding = 0) uniform sampler2D uSlices[15];
layout(set = 0, binding = 1) uniform texture2D uTransfer;
layout(set = 0, binding = 2) uniform sampler uLinear;
layout(set = 0, binding = 3) uniform March {
    vec4 extinction;
    float stepLength;
    int steps;
} uMarch;

layout(location = 0) in vec3 vRayStart;
layout(location = 1) in vec3 vRayDir;
layout(location = 0) out vec4 outColor;

const int kMaxSteps = 64;

void main() {
    vec3 transmittance = vec3(1.0);
    vec3 radiance = vec3(0.0);
    for (int step = 0; step < kMaxSteps; step++) {
        if (step >= uMarch.steps) {
            break;
        }
        vec3 p = vRayStart + vRayDir * (float(step) * uMarch.stepLength);
        int slice = int(clamp(p.z, 0.0, 1.0) * 14.0);
        float density = 0.0;
        for (int s = 0; s < 15; ++s) {
            density += (s == slice) ? textureLod(uSlices[s], p.xy, 0.0).r : 0.0;
        }
        vec4 colour = textureLod(sampler2D(uTransfer, uLinear), vec2(density, 0.5), 0.0);
        radiance += transmittance * colour.rgb * colour.a;
        transmittance *= exp(-uMarch.extinction.rgb * density * uMarch.stepLength);
        if (max(transmittance.r, max(transmittance.g, transmittance.b)) < 0.01) {
            break;
        }
    }
    outColor = vec4(radiance, 1.0 - transmittance.g);
}
