#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of rectify_directional.frag: directional light (orthographic map), S only.
#define COMPUTE_FORM 1
#define RECTIFY_DIRECTIONAL 1
#include "minmax/rectify.glsl"
