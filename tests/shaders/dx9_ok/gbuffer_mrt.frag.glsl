#version 450
// A DX9-class pixel shader that uses everything the profile allows: textureLod and texture,
// a loop with a fixed bound and an int counter, discard (texkill), derivatives, a uniform
// block, push constants, four render targets and a depth write.
layout(set = 0, binding = 0) uniform sampler2D uLayers[4];
layout(set = 0, binding = 1) uniform samplerCube uEnvironment;
layout(set = 0, binding = 2) uniform sampler2DShadow uShadow;
layout(set = 0, binding = 3) uniform Frame {
    mat4 lightFromWorld;
    vec4 tint;
    vec2 texelSize;
    int activeLayers;
} uFrame;
layout(push_constant) uniform Push {
    float lod;
    float alphaCutoff;
} pc;

layout(location = 0) in vec2 vUv;
layout(location = 1) in vec3 vWorld;
layout(location = 2) in vec3 vNormal;

layout(location = 0) out vec4 outAlbedo;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outLight;
layout(location = 3) out vec4 outMoments;

void main() {
    vec4 albedo = vec4(0.0);
    for (int i = 0; i < 4; ++i) {
        if (i >= uFrame.activeLayers) {
            break;
        }
        vec2 shifted = vUv + float(i) * uFrame.texelSize;
        albedo += textureLod(uLayers[i], shifted, pc.lod) * (1.0 / float(i + 1));
    }
    if (albedo.a < pc.alphaCutoff) {
        discard;
    }
    vec4 lightPos = uFrame.lightFromWorld * vec4(vWorld, 1.0);
    float lit = texture(uShadow, vec3(lightPos.xy / lightPos.w, lightPos.z / lightPos.w));
    vec3 n = normalize(vNormal);
    vec3 env = textureLod(uEnvironment, n, 2.0).rgb;
    float depth = gl_FragCoord.z;
    outAlbedo = albedo * uFrame.tint;
    outNormal = vec4(n * 0.5 + 0.5, 1.0);
    outLight = vec4(env * lit, 1.0);
    outMoments = vec4(depth, depth * depth, dFdx(depth), dFdy(depth));
    gl_FragDepth = clamp(depth + fwidth(depth), 0.0, 1.0);
}
