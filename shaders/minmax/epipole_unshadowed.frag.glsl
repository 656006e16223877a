#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: no geometry.
#define SHADOW_NONE 1
#include "minmax/epipole.glsl"
