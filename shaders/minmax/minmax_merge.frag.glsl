#version 450
#extension GL_GOOGLE_include_directive : require
// The even levels of the min-max tree, built in the second ping-pong texture, copied into the
// same rectangle of the first, so that the traversal reads every texel from one texture
// (engine/passes/minmax/tree_atlas.hpp). One draw per even level, its rectangle the scissor.
#include "common/fields.glsl"
#include "minmax/minmax_push_constants.glsl.h"

layout(set = 0, binding = 0) uniform sampler2D evenLevels;
layout(push_constant) uniform Atlas {
    VS_MINMAX_MERGE_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} atlas;

layout(location = 0) out vec4 children;

void main() {
    children = textureLod(evenLevels, (floor(gl_FragCoord.xy) + 0.5) / atlas.size.xy, 0.0);
}
