#version 450
// Violation: five colour outputs; DX9 MRT stops at four (COLOR0..COLOR3).
layout(location = 0) in vec4 vValue;
layout(location = 0) out vec4 out0;
layout(location = 1) out vec4 out1;
layout(location = 2) out vec4 out2;
layout(location = 3) out vec4 out3;
layout(location = 4) out vec4 outExtra;
void main() {
    out0 = vValue;
    out1 = vValue * 2.0;
    out2 = vValue * 3.0;
    out3 = vValue * 4.0;
    outExtra = vValue * 5.0;
}
