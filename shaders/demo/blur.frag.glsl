#version 450
#extension GL_GOOGLE_include_directive : require
#include "demo/demo.glsl"
#include "demo/params.glsl"

layout(set = 0, binding = 0) uniform sampler2D source;
layout(location = 0) out vec4 outColor;

void main() { outColor = demoBlur(source, gl_FragCoord.xy, params.size, params.axis, params.sigma); }
