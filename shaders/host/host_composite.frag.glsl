#version 450
#extension GL_GOOGLE_include_directive : require
#include "host/host_composite_body.glsl"
