#include "raymarch/raymarch.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 4, rgba32f) uniform writeonly image2D scatter;

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(vec2(texel), frame.imageSize.xy))) {
        return;
    }
    imageStore(scatter, texel, vec4(marchRay(vec2(texel) + 0.5), 1.0));
}
