#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: directional light (closed-form lit runs).
#define SCATTER_DIRECTIONAL 1
#include "minmax/scatter.glsl"
