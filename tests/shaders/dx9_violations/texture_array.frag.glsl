#version 450
// Violation: a texture array (OpTypeImage Arrayed=1) is Direct3D 10; DX9 pixel shaders bind
// separate 2D or 3D textures.
layout(set = 0, binding = 6) uniform sampler2DArray uCascades;
layout(location = 0) in vec3 vUvLayer;
layout(location = 0) out vec4 outColor;
void main() {
    outColor = textureLod(uCascades, vUvLayer, 0.0);
}
