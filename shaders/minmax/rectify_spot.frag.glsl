#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: spot light, S (the fragment form rectifies T in a pass of its own:
// rectify_light_factor.frag).
#include "minmax/rectify.glsl"
