#version 450
// Violation: floatBitsToUint reinterprets bits (OpBitcast float -> uint); SM3 cannot.
layout(location = 0) in float vDepth;
layout(location = 0) out vec4 outColor;
void main() {
    uint bits = floatBitsToUint(vDepth);
    outColor = vec4(float(bits));
}
