#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: a medium that only absorbs: the transmittance draw alone.
#define NO_SCATTER 1
#include "host/host_composite_body.glsl"
