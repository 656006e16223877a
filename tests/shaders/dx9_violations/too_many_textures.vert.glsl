#version 450
// Violation: 5 vertex textures; vs_3_0 has 4 vertex samplers.
layout(set = 0, binding = 0) uniform sampler2D uHeight[5];
layout(location = 0) in vec2 aUv;
layout(location = 0) out float vHeight;
void main() {
    float h = 0.0;
    for (int i = 0; i < 5; ++i) {
        h += textureLod(uHeight[i], aUv, 0.0).r;
    }
    vHeight = h;
    gl_Position = vec4(aUv, h, 1.0);
}
