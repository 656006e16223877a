#version 450
// Violation: an integer texel offset (ConstOffset image operand); offset the coordinate instead.
layout(set = 0, binding = 0) uniform sampler2D uColor;
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() {
    outColor = textureLodOffset(uColor, vUv, 0.0, ivec2(1, 0));
}
