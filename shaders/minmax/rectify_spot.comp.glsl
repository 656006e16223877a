#version 450
#extension GL_GOOGLE_include_directive : require
// Spot light, S and T (falloff), in one pass (the fragment form: rectify_spot.frag and
// rectify_light_factor.frag).
#define COMPUTE_FORM 1
#define RECTIFY_T 1
#include "minmax/rectify.glsl"
