// Rectification (algorithm.md 4): S[alpha_r, column j] = the largest camera angle beta at
// which the light ray (alpha_r, centre of j) is still lit; with RECTIFY_T also the light
// factor T = spot falloff * projector colour of that light ray (algorithm.md 8).
#include "common/frame.glsl"
#include "common/lighting.glsl"
#include "minmax/minmax.glsl"

layout(location = 0) out float rectified;
#if defined(RECTIFY_T)
layout(location = 1) out vec4 lightFactor;
#endif


float biased(float stored) {
    return stored * (1.0 + frame.shadowParams.w) + frame.shadowOrigin.w;
}

void main() {
    float j = floor(gl_FragCoord.x);
    float r = floor(gl_FragCoord.y);
    float alpha = mm.u1.w + (r + 0.5) / mm.grid.x * mm.u2.w;
    vec3 w = cos(alpha) * mm.u1.xyz + sin(alpha) * mm.u2.xyz;
    float g = (j + 0.5) * mm.grid.z;
#if defined(RECTIFY_DIRECTIONAL) && defined(SHADOW_NONE)
    rectified = kPi;
#elif defined(RECTIFY_DIRECTIONAL)
    // The light line E + g w + u l is one texel of the orthographic map: that of E + g w.
    vec3 p = frame.cameraPosition.xyz + g * w;
    vec3 centre = frame.shadowOrigin.xyz + frame.shadowParams.z * frame.lightForward.xyz;
    vec2 uv = vec2(0.5 + 0.5 * dot(p - centre, frame.lightRight.xyz) / frame.shadowParams.z,
                   0.5 - 0.5 * dot(p - centre, frame.lightUp.xyz) / frame.shadowParams.z);
    rectified = kPi;
    if (all(greaterThanEqual(uv, vec2(0.0))) && all(lessThan(uv, vec2(1.0)))) {
        float stored = textureLod(shadowMap, uv, 0.0).r;
        if (stored < 0.5 * 1.0e30) {
            float uOcc = dot(frame.cameraPosition.xyz - frame.shadowOrigin.xyz,
                             frame.lightForward.xyz) - biased(stored);
            rectified = atan(g, uOcc);
        }
    }
#else
    vec3 dir = -mm.l.xyz * cos(g) + w * sin(g);
    float stored = 1.0e30;
    bool inMap = true;
#if defined(SHADOW_NONE)
    // No geometry: every light ray is unoccluded.
#elif defined(SHADOW_CUBE)
    stored = textureLod(shadowMap, dir, 0.0).r;
#else
    float z = dot(dir, frame.lightForward.xyz);
    vec2 xy = vec2(dot(dir, frame.lightRight.xyz), dot(dir, frame.lightUp.xyz)) /
              (max(z, 1e-30) * frame.lightUp.w);
    inMap = z > 0.0 && abs(xy.x) <= 1.0 && abs(xy.y) <= 1.0;
    if (inMap) {
        stored = textureLod(shadowMap, vec2(0.5 + 0.5 * xy.x, 0.5 - 0.5 * xy.y), 0.0).r;
    }
#endif
    if (!inMap) {
        rectified = 0.0;  // outside the spot map: no light
    } else if (stored >= 0.5 * 1.0e30) {
        rectified = kPi;  // nothing occludes this light ray
    } else {
        float t = biased(stored);
        rectified = atan(t * sin(g), mm.l.w - t * cos(g));
    }
#if defined(RECTIFY_T)
    lightFactor = vec4(spotFalloff(dir) * projectorColour(dir), 0.0);
#endif
#endif
}
