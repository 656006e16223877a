#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of epipole_unshadowed.frag.
#define COMPUTE_FORM 1
// Variant: no geometry.
#define SHADOW_NONE 1
#include "minmax/epipole.glsl"
