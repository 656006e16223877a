#version 450
// Violation: textureGather (OpImageGather) is Shader Model 4.1, not DX9-class.
layout(set = 0, binding = 0) uniform sampler2D uDepth;
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() {
    outColor = textureGather(uDepth, vUv);
}
