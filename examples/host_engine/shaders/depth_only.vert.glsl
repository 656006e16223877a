#version 450
// Depth-only raster: the camera's depth pre-pass and each layer of the light's shadow map.
// `invariant` keeps the depth equal to surface.vert's, which the surface pass tests EQUAL.

layout(location = 0) in vec3 position;
layout(push_constant) uniform Push {
    mat4 viewProjection;  // world -> Vulkan clip space
};

invariant gl_Position;

void main() {
    gl_Position = viewProjection * vec4(position, 1.0);
}
