#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: the transmittance AOV alone, exp(-sigma_t d): it reads no surface and no scattering.
#define TRANSMITTANCE 1
#include "composite/composite_body.glsl"
