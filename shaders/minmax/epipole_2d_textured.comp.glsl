#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of epipole_2d_textured.frag.
#define COMPUTE_FORM 1
// Variant: textured spot.
#define LIGHT_TEXTURE 1
#include "minmax/epipole.glsl"
