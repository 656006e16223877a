#version 450
#extension GL_GOOGLE_include_directive : require
// Rasterises the scene from the light (one cube face, the spot frustum or the orthographic
// directional map; engine/scene/light_projection.hpp).
#include "shadow/shadow_params.glsl"

layout(location = 0) in vec3 position;
layout(location = 0) out vec3 worldPosition;

void main() {
    worldPosition = position;
    gl_Position = shadow.viewProjection * vec4(position, 1.0);
}
