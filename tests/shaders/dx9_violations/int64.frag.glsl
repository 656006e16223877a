#version 450
#extension GL_ARB_gpu_shader_int64 : require
// Violation: a 64-bit integer type (OpTypeInt 64, capability Int64).
layout(push_constant) uniform Push { int64_t seed; } pc;
layout(location = 0) out vec4 outColor;
void main() {
    int64_t scaled = pc.seed * 3l;
    outColor = vec4(float(scaled));
}
