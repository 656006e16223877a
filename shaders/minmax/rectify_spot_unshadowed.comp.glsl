#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of rectify_spot_unshadowed.frag: spot light without geometry: S = pi, and T (falloff).
#define COMPUTE_FORM 1
#define SHADOW_NONE 1
#define RECTIFY_T 1
#include "minmax/rectify.glsl"
