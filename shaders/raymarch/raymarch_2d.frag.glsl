#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: 2d. The body is in the included file.

#include "raymarch/raymarch_frag_main.glsl"
