#version 450
// Violation: texelFetch is an integer-addressed texel load (OpImageFetch), which SM3 lacks.
layout(set = 0, binding = 0) uniform sampler2D uDensity;
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() {
    outColor = texelFetch(uDensity, ivec2(vUv * 64.0), 0);
}
