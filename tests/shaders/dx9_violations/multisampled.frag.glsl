#version 450
// Violation: a multisampled texture (OpTypeImage MS=1), readable only through texelFetch;
// DX9 resolves MSAA surfaces before a shader may read them.
layout(set = 0, binding = 0) uniform sampler2DMS uSamples;
layout(location = 0) out vec4 outColor;
void main() {
    outColor = texelFetch(uSamples, ivec2(gl_FragCoord.xy), 1);
}
