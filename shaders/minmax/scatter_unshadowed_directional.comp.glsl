#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of scatter_unshadowed_directional.frag.
#define COMPUTE_FORM 1
// Variant: directional light, nothing casting a shadow into the visible volume.
#define SCATTER_DIRECTIONAL 1
#include "minmax/scatter_unshadowed.glsl"
