#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: a medium that only absorbs (sigma_s = 0): transmittance, no in-scattering.
#define NO_SCATTER 1
#include "composite/composite_body.glsl"
