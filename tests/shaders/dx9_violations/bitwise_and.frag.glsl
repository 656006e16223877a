#version 450
// Violation: integer bitwise AND (OpBitwiseAnd); SM3 has no integer ALU beyond loop counters.
layout(push_constant) uniform Push { int mask; } pc;
layout(location = 0) flat in int vFlags;
layout(location = 0) out vec4 outColor;
void main() {
    int selected = vFlags & pc.mask;
    outColor = vec4(float(selected));
}
