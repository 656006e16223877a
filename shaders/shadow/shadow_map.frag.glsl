#version 450
#extension GL_GOOGLE_include_directive : require
// Stores the distance from the light (directional: from the start plane, along the light)
// to the nearest surface, which is what visibility lookups compare against.
#include "shadow/shadow_params.glsl"

layout(location = 0) in vec3 worldPosition;
layout(location = 0) out float distanceToLight;

void main() {
    vec3 d = worldPosition - shadow.origin.xyz;
    distanceToLight = shadow.forward.w > 0.5 ? dot(d, shadow.forward.xyz) : length(d);
}
