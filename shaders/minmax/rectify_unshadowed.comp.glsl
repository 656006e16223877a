#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of rectify_unshadowed.frag: point or directional light without geometry: S = pi everywhere.
#define COMPUTE_FORM 1
#define SHADOW_NONE 1
#include "minmax/rectify.glsl"
