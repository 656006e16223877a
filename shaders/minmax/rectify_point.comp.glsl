#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of rectify_point.frag: point light (cube map), S only.
#define COMPUTE_FORM 1
#define SHADOW_CUBE 1
#include "minmax/rectify.glsl"
