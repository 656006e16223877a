#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: 2d_textured. The body is in the included file.
#define LIGHT_TEXTURE 1
#include "raymarch/raymarch_frag_main.glsl"
