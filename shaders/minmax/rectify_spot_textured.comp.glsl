#version 450
#extension GL_GOOGLE_include_directive : require
// Spot light with a projector texture, S and T (falloff * texture), in one pass (the fragment
// form: rectify_spot.frag and rectify_light_factor_textured.frag).
#define COMPUTE_FORM 1
#define RECTIFY_T 1
#define LIGHT_TEXTURE 1
#include "minmax/rectify.glsl"
