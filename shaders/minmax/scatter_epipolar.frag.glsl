#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: point and spot lights (plain or per-row prefix sums, by mm.textured).
#include "minmax/scatter.glsl"
