#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: point light (cube map), S only.
#define SHADOW_CUBE 1
#include "minmax/rectify.glsl"
