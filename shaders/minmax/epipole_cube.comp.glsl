#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of epipole_cube.frag.
#define COMPUTE_FORM 1
// Variant: point light (cube map).
#define SHADOW_CUBE 1
#include "minmax/epipole.glsl"
