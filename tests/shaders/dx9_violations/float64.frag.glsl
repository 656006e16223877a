#version 450
// Violation: double precision (OpTypeFloat 64, capability Float64).
layout(push_constant) uniform Push { double scale; } pc;
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() {
    dvec2 uv = dvec2(vUv) * pc.scale;
    outColor = vec4(vec2(uv), 0.0, 1.0);
}
