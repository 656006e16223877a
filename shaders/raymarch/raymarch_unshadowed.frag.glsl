#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: unshadowed. The body is in the included file.
#define SHADOW_NONE 1
#include "raymarch/raymarch_frag_main.glsl"
