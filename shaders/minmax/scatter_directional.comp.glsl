#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of scatter_directional.frag.
#define COMPUTE_FORM 1
// Variant: directional light (closed-form lit runs).
#define SCATTER_DIRECTIONAL 1
#include "minmax/scatter.glsl"
