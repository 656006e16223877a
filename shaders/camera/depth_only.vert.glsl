#version 450
#extension GL_GOOGLE_include_directive : require
// The camera's depth alone (the camera pass's pre-pass, and the bare depth-only pass it is
// measured against): the position exactly as camera/surface.vert computes it (invariant, so
// that the camera pass can test its depth for equality with this one's).
#include "common/frame.glsl"

layout(location = 0) in vec3 position;
invariant gl_Position;

void main() {
    gl_Position = frame.cameraViewProjection * vec4(position, 1.0);
}
