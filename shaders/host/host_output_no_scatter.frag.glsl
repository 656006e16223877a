#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: a medium that only absorbs: transmittance, and a black scatter image.
#define NO_SCATTER 1
#include "host/host_output_body.glsl"
