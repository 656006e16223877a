#version 450
// Violation: gl_HelperInvocation (BuiltIn HelperInvocation); SM3 exposes no helper lanes.
layout(location = 0) out vec4 outColor;
void main() {
    outColor = gl_HelperInvocation ? vec4(0.0) : vec4(1.0);
}
