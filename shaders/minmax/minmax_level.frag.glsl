#version 450
#extension GL_GOOGLE_include_directive : require
// One level of the per-row min-max mipmap (algorithm.md 6): node n of level k holds the min
// and max of children 2n and 2n+1 of level k-1; the last node of an odd-width level copies
// its lone child. Rendered into the level's x range of its atlas (the scissor).

layout(set = 0, binding = 0) uniform sampler2D previous;  // S (level 1) or the other atlas
layout(push_constant) uniform Level {
    vec4 source;  // x offset of level k-1, its width, texture width, 1 if it is S (R only)
    vec4 target;  // x offset of level k, rows
} level;

layout(location = 0) out vec2 minMax;

vec2 child(float n, float y) {
    vec2 size = vec2(level.source.z, level.target.y);
    vec2 v = textureLod(previous, (vec2(level.source.x + n, y) + 0.5) / size, 0.0).rg;
    return level.source.w > 0.5 ? vec2(v.r, v.r) : v;
}

void main() {
    float n = floor(gl_FragCoord.x) - level.target.x;
    float y = floor(gl_FragCoord.y);
    vec2 left = child(2.0 * n, y);
    vec2 right = 2.0 * n + 1.0 < level.source.y ? child(2.0 * n + 1.0, y) : left;
    minMax = vec2(min(left.x, right.x), max(left.y, right.y));
}
