#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of scatter_unshadowed.frag.
#define COMPUTE_FORM 1
// Variant: point and spot lights, nothing casting a shadow into the visible volume.
#include "minmax/scatter_unshadowed.glsl"
