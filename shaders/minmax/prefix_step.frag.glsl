#version 450
#extension GL_GOOGLE_include_directive : require
// One log-step (Hillis-Steele) pass of the per-row prefix sums: out(j) = in(j) + in(j - k)
// for j >= k, with k doubling each pass.

layout(set = 0, binding = 0) uniform sampler2D partial;
layout(push_constant) uniform Step {
    vec4 size;  // width, height, k
} step;

layout(location = 0) out vec4 sum;

void main() {
    vec2 at = floor(gl_FragCoord.xy);
    vec4 value = textureLod(partial, (at + 0.5) / step.size.xy, 0.0);
    if (at.x >= step.size.z) {
        value += textureLod(partial, (at - vec2(step.size.z, 0.0) + 0.5) / step.size.xy, 0.0);
    }
    sum = value;
}
