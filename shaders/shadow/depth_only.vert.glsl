#version 450
#extension GL_GOOGLE_include_directive : require
// The shadow map's geometry from the light, depth alone: the bare depth-only pass the
// shadow-map pass is measured against (docs/results.md, "Geometry passes on a real model").
#include "shadow/shadow_params.glsl"

layout(location = 0) in vec3 position;

void main() {
    gl_Position = shadow.viewProjection * vec4(position, 1.0);
}
