#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: spot light with a projector texture, S and T (falloff * texture).
#define RECTIFY_T 1
#define LIGHT_TEXTURE 1
#include "minmax/rectify.glsl"
