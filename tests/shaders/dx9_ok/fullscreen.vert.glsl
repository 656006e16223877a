#version 450
// The fullscreen triangle every full-screen pass uses. gl_VertexIndex stands in for a tiny
// vertex stream on DX9, so it is allowed (see engine/dx9/README.md).
layout(location = 0) out vec2 vUv;
void main() {
    vec2 corner = vec2(float((gl_VertexIndex == 1) ? 2 : 0), float((gl_VertexIndex == 2) ? 2 : 0));
    vUv = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
