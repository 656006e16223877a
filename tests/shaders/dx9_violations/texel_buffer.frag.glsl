#version 450
// Violation: a uniform texel buffer (samplerBuffer, OpTypeImage Dim Buffer).
layout(set = 0, binding = 4) uniform samplerBuffer uTable;
layout(location = 0) flat in int vIndex;
layout(location = 0) out vec4 outColor;
void main() {
    outColor = texelFetch(uTable, vIndex);
}
