#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: point light (cube map).
#define SHADOW_CUBE 1
#include "minmax/epipole.glsl"
