#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: a scene without a medium: the surface alone.
#define NO_MEDIUM 1
#include "composite/composite_body.glsl"
