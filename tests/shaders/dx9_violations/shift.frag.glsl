#version 450
// Violation: a left shift (OpShiftLeftLogical) to build a bit mask.
layout(location = 0) flat in int vLayer;
layout(location = 0) out vec4 outColor;
void main() {
    int bit = 1 << vLayer;
    outColor = vec4(float(bit));
}
