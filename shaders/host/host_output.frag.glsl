#version 450
#extension GL_GOOGLE_include_directive : require
#include "host/host_output_body.glsl"
