#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of rectify_spot_textured.frag: spot light with a projector texture, S and T (falloff * texture).
#define COMPUTE_FORM 1
#define RECTIFY_T 1
#define LIGHT_TEXTURE 1
#include "minmax/rectify.glsl"
