#version 450
// Diffuse surfaces lit by the scene's spot or point light through the engine's own shadow
// map (standard depth, one layer per light view), the light dimmed by the medium on its way.
// This is the host's shading, for the composited picture only: volshadow never sees it.

layout(set = 0, binding = 0) uniform Lighting {
    mat4 shadowViewProjection[6];  // world -> clip of each shadow-map layer
    vec4 lightPosition;            // w: layers (1 spot, 6 point)
    vec4 lightDirection;           // spot: the direction light travels; w: cos(outer cone)
    vec4 lightIntensity;           // I0 per channel; w: cos(inner cone)
    vec4 sigmaT;                   // the medium's extinction per channel
};
layout(set = 0, binding = 1) uniform sampler2DArrayShadow shadowMap;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec3 surfaceAlbedo;
layout(location = 0) out vec4 radiance;

// The layer that sees `d` (from the light): a point light's faces in Vulkan's cube order.
int layerOf(vec3 d) {
    if (lightPosition.w < 1.5) {
        return 0;
    }
    vec3 a = abs(d);
    if (a.x >= a.y && a.x >= a.z) {
        return d.x >= 0.0 ? 0 : 1;
    }
    if (a.y >= a.z) {
        return d.y >= 0.0 ? 2 : 3;
    }
    return d.z >= 0.0 ? 4 : 5;
}

float visibility(vec3 p, vec3 n) {
    // A normal offset instead of a depth bias: D16 steps grow with distance.
    vec3 offset = p + n * 0.03;
    int layer = layerOf(offset - lightPosition.xyz);
    vec4 clip = shadowViewProjection[layer] * vec4(offset, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    if (clip.w <= 0.0 || any(greaterThan(abs(ndc.xy), vec2(1.0)))) {
        return 0.0;  // outside the spot's map: outside its cone
    }
    return texture(shadowMap, vec4(ndc.xy * 0.5 + 0.5, float(layer), ndc.z));
}

void main() {
    vec3 n = normalize(worldNormal);
    vec3 toLight = lightPosition.xyz - worldPosition;
    float d = length(toLight);
    vec3 l = toLight / d;
    float cone = 1.0;
    if (lightPosition.w < 1.5) {
        cone = smoothstep(lightDirection.w, lightIntensity.w, dot(-l, lightDirection.xyz));
    }
    vec3 irradiance = lightIntensity.rgb * cone * max(dot(n, l), 0.0) / (d * d) *
                      exp(-sigmaT.rgb * d) * visibility(worldPosition, n);
    radiance = vec4(surfaceAlbedo / 3.14159265 * irradiance, 1.0);
}
