#version 450
// Violation: 17 textures (an array of 16 combined samplers plus one separate texture), one
// more than a DX9 pixel shader has samplers.
layout(set = 0, binding = 0) uniform sampler2D uSlices[16];
layout(set = 0, binding = 1) uniform texture2D uExtra;
layout(set = 0, binding = 2) uniform sampler uPoint;
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() {
    vec4 sum = textureLod(sampler2D(uExtra, uPoint), vUv, 0.0);
    for (int i = 0; i < 16; ++i) {
        sum += textureLod(uSlices[i], vUv, 0.0);
    }
    outColor = sum;
}
