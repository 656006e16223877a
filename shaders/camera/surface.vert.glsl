#version 450
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 texcoord;
// As in camera/depth_only.vert: the depth pre-pass's depths are this pass's, bit for bit.
invariant gl_Position;

void main() {
    worldPosition = position;
    worldNormal = normal;
    texcoord = uv;
    gl_Position = frame.cameraViewProjection * vec4(position, 1.0);
}
