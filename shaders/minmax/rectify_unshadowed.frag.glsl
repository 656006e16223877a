#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: point or directional light without geometry: S = pi everywhere.
#define SHADOW_NONE 1
#include "minmax/rectify.glsl"
