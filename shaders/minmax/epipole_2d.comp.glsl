#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of epipole_2d.frag.
#define COMPUTE_FORM 1
// Variant: spot or directional (2D shadow map).
#include "minmax/epipole.glsl"
