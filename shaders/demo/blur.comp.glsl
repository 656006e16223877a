#version 450
#extension GL_GOOGLE_include_directive : require
#include "demo/demo.glsl"
#include "demo/params.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D source;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D target;

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(vec2(texel), params.size))) {
        return;
    }
    imageStore(target, texel,
               demoBlur(source, vec2(texel) + 0.5, params.size, params.axis, params.sigma));
}
