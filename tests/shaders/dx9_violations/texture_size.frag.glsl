#version 450
// Violation: textureSize (OpImageQuerySizeLod); pass sizes as uniforms instead.
layout(set = 0, binding = 0) uniform sampler2D uShadowMap;
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() {
    vec2 texel = 1.0 / vec2(textureSize(uShadowMap, 0));
    outColor = textureLod(uShadowMap, vUv + texel, 0.0);
}
