#version 450
// Violation: a storage image (OpTypeImage Sampled=2) and an imageStore into it.
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D uScatter;
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() {
    imageStore(uScatter, ivec2(gl_FragCoord.xy), vec4(vUv, 0.0, 1.0));
    outColor = vec4(1.0);
}
