#version 450
// The surface pass: the pre-pass's transform (see depth_only.vert) and what the shading needs.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 albedo;
layout(push_constant) uniform Push {
    mat4 viewProjection;
};

invariant gl_Position;
layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec3 surfaceAlbedo;

void main() {
    gl_Position = viewProjection * vec4(position, 1.0);
    worldPosition = position;
    worldNormal = normal;
    surfaceAlbedo = albedo;
}
