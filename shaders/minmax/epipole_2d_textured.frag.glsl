#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: textured spot.
#define LIGHT_TEXTURE 1
#include "minmax/epipole.glsl"
