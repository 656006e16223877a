#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: spot or directional (2D shadow map).
#include "minmax/epipole.glsl"
