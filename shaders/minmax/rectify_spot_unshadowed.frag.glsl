#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: spot light without geometry: S = pi, and T (falloff).
#define SHADOW_NONE 1
#define RECTIFY_T 1
#include "minmax/rectify.glsl"
