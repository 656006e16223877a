#version 450
// One triangle that covers the viewport; fragment passes run once per target texel.

void main() {
    vec2 corner = vec2(float((gl_VertexIndex == 1) ? 3 : -1),
                             float((gl_VertexIndex == 2) ? 3 : -1));
    gl_Position = vec4(corner, 0.0, 1.0);
}
