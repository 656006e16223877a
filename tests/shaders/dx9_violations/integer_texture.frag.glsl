#version 450
// Violation: an integer texture (usampler2D) and an integer colour output; DX9 has no integer
// formats.
layout(set = 0, binding = 0) uniform usampler2D uIds;
layout(location = 0) in vec2 vUv;
layout(location = 0) out uvec4 outIds;
void main() {
    outIds = textureLod(uIds, vUv, 0.0);
}
