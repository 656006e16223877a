#version 450
#extension GL_GOOGLE_include_directive : require
#include "demo/demo.glsl"
#include "demo/params.glsl"

layout(location = 0) out vec4 outColor;

void main() { outColor = demoPattern(gl_FragCoord.xy, params.size, params.frequency); }
