#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: spot light, S and T (falloff).
#define RECTIFY_T 1
#include "minmax/rectify.glsl"
