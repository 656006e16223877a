#version 450
// A vs_3_0 style vertex shader: vertex texture fetch through textureLod with the 4-texture
// vertex limit, a uniform block and push constants.
layout(set = 0, binding = 0) uniform sampler2D uHeight[3];
layout(set = 0, binding = 1) uniform sampler2D uMask;
layout(set = 0, binding = 2) uniform Camera {
    mat4 clipFromWorld;
    vec4 scale;
} uCamera;
layout(push_constant) uniform Push {
    vec2 gridOrigin;
} pc;

layout(location = 0) in vec2 aGrid;
layout(location = 0) out vec2 vUv;
layout(location = 1) out vec3 vWorld;

void main() {
    vec2 uv = aGrid + pc.gridOrigin;
    float h = 0.0;
    for (int i = 0; i < 3; ++i) {
        h += textureLod(uHeight[i], uv, float(i)).r;
    }
    h *= textureLod(uMask, uv, 0.0).r;
    vec3 world = vec3(uv.x, h * uCamera.scale.y, uv.y);
    vUv = uv;
    vWorld = world;
    gl_Position = uCamera.clipFromWorld * vec4(world, 1.0);
}
