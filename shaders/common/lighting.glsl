// Light arriving at a point without occlusion, the phase function, and shadow-map
// visibility. Define SHADOW_CUBE (point light cube map), SHADOW_NONE (no geometry) or
// neither (2D map: spot or directional), and LIGHT_TEXTURE for a projector texture, before
// including. The C++ twin is engine/reference (double precision) and
// engine/scene/light_projection.cpp (the map layout).

#if defined(SHADOW_CUBE)
layout(set = 0, binding = 1) uniform samplerCube shadowMap;
#elif !defined(SHADOW_NONE)
layout(set = 0, binding = 1) uniform sampler2D shadowMap;
#endif
#if defined(LIGHT_TEXTURE)
layout(set = 0, binding = 2) uniform sampler2D lightTexture;
#endif

float henyeyGreenstein(float cosTheta, float g) {
    float denom = max(1.0 + g * g - 2.0 * g * cosTheta, 1e-6);
    return (1.0 - g * g) / (4.0 * kPi * denom * sqrt(denom));
}

// KHR_lights_punctual's recommended smooth spot falloff.
float spotFalloff(vec3 travel) {
    float cosOuter = frame.lightForward.w;
    float cosInner = frame.lightRight.w;
    float scale = 1.0 / max(0.001, cosInner - cosOuter);
    float t = clamp((dot(frame.lightForward.xyz, travel) - cosOuter) * scale, 0.0, 1.0);
    return t * t;
}

// Projector texture of a spot light, mapped like the spot shadow map.
vec3 projectorColour(vec3 travel) {
#if defined(LIGHT_TEXTURE)
    float z = dot(travel, frame.lightForward.xyz);
    if (z <= 0.0) {
        return vec3(0.0);
    }
    vec2 xy = vec2(dot(travel, frame.lightRight.xyz), dot(travel, frame.lightUp.xyz)) /
              (z * frame.lightUp.w);
    if (abs(xy.x) > 1.0 || abs(xy.y) > 1.0) {
        return vec3(0.0);
    }
    return textureLod(lightTexture, vec2(0.5 + 0.5 * xy.x, 0.5 - 0.5 * xy.y), 0.0).rgb;
#else
    return vec3(1.0);
#endif
}

// Radiance arriving at `p` from the light if nothing blocks it; `travel` is the unit
// direction the light moves in at p.
vec3 incidentRadiance(vec3 p, out vec3 travel, out float lightDistance) {
    if (frame.lightPosition.w == kLightDirectional) {
        travel = frame.lightForward.xyz;
        lightDistance = 0.0;
        return frame.lightIntensity.rgb;
    }
    vec3 d = p - frame.lightPosition.xyz;
    // Keeps 1/d^2 finite at the light itself.
    float distance2 = max(dot(d, d), 1e-12);
    lightDistance = sqrt(distance2);
    travel = d / lightDistance;
    vec3 radiance = frame.lightIntensity.rgb / distance2;
    if (frame.lightPosition.w == kLightSpot) {
        radiance *= spotFalloff(travel) * projectorColour(travel);
    }
    return radiance;
}

// 1 where `p` sees the light according to the shadow map, else 0.
float shadowVisibility(vec3 p) {
#if defined(SHADOW_NONE)
    return 1.0;
#else
    float relativeBias = frame.shadowParams.w;
    float absoluteBias = frame.shadowOrigin.w;
    float distance;
    float stored;
#if defined(SHADOW_CUBE)
    vec3 d = p - frame.shadowOrigin.xyz;
    distance = length(d);
    if (distance <= 0.0) {
        return 1.0;
    }
    stored = textureLod(shadowMap, d, 0.0).r;
#else
    vec2 uv;
    if (frame.lightPosition.w == kLightDirectional) {
        vec3 centre = frame.shadowOrigin.xyz + frame.shadowParams.z * frame.lightForward.xyz;
        vec3 rel = p - centre;
        uv = vec2(0.5 + 0.5 * dot(rel, frame.lightRight.xyz) / frame.shadowParams.z,
                  0.5 - 0.5 * dot(rel, frame.lightUp.xyz) / frame.shadowParams.z);
        distance = dot(p - frame.shadowOrigin.xyz, frame.lightForward.xyz);
        if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) {
            return 1.0;  // the map covers all geometry: nothing occludes out there
        }
    } else {
        vec3 d = p - frame.shadowOrigin.xyz;
        float z = dot(d, frame.lightForward.xyz);
        if (z <= 0.0) {
            return 0.0;
        }
        vec2 xy = vec2(dot(d, frame.lightRight.xyz), dot(d, frame.lightUp.xyz)) /
                  (z * frame.lightUp.w);
        if (abs(xy.x) > 1.0 || abs(xy.y) > 1.0) {
            return 0.0;  // outside the spot map: outside the cone, no light
        }
        uv = vec2(0.5 + 0.5 * xy.x, 0.5 - 0.5 * xy.y);
        distance = length(d);
    }
    stored = textureLod(shadowMap, uv, 0.0).r;
#endif
    return distance <= stored * (1.0 + relativeBias) + absoluteBias ? 1.0 : 0.0;
#endif
}
