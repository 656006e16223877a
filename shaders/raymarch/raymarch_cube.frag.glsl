#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: cube. The body is in the included file.
#define SHADOW_CUBE 1
#include "raymarch/raymarch_frag_main.glsl"
