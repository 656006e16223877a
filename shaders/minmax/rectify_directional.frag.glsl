#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: directional light (orthographic map), S only.
#define RECTIFY_DIRECTIONAL 1
#include "minmax/rectify.glsl"
