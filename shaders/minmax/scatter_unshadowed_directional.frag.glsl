#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: directional light, nothing casting a shadow into the visible volume.
#define SCATTER_DIRECTIONAL 1
#include "minmax/scatter_unshadowed.glsl"
