#version 450
#extension GL_GOOGLE_include_directive : require
// "rectify T" of a spot light: T (falloff), a texel a fragment.
#define RECTIFY_T 1
#define RECTIFY_T_ONLY 1
#define SHADOW_NONE 1  // T reads no shadow map
#include "minmax/rectify.glsl"
