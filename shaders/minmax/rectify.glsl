// Rectification (algorithm.md 4): S[alpha_r, column j] = the largest camera angle beta at
// which the light ray (alpha_r, centre of j) is still lit; with RECTIFY_T also the light
// factor T = spot falloff * projector colour of that light ray (algorithm.md 8). S goes to
// level 1 of the tree atlas, two columns a texel: texel n = (S_2n, S_2n, S_2n+1, S_2n+1), the
// last one of an odd column count copying S_2n into both halves (tree_atlas.hpp); T to texel
// (column, row) of a texture of the atlas's size. Both forms run the same functions: the
// compute form (COMPUTE_FORM, 8x8 groups over the level-1 texels x slices) computes a texel
// of level 1 and the T of its two columns per invocation; the fragment form writes a colour
// attachment, a texel of level 1 a fragment, and T in a pass of its own (RECTIFY_T_ONLY,
// "rectify T", a texel of T a fragment over columns x slices). With both in one pass, every
// fragment of columns x slices ran the level-1 texel's two shadow-map reads too, masked where
// it wrote none (colonnade's rectify at 1024 slices: 14 ms).
#include "common/frame.glsl"
#include "common/lighting.glsl"
#include "minmax/minmax.glsl"

#if defined(COMPUTE_FORM)
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 6, rgba32f) uniform writeonly image2D levelOneImage;
#if defined(RECTIFY_T)
layout(set = 0, binding = 7, rgba32f) uniform writeonly image2D lightFactorImage;
#endif
#elif defined(RECTIFY_T_ONLY)
layout(location = 0) out vec4 lightFactor;
#else
layout(location = 0) out vec4 levelOne;
#endif

float biased(float stored) {
    return stored * (1.0 + frame.shadowParams.w) + frame.shadowOrigin.w;
}

// The light ray of texel `at` (column, row): w, the unit direction of its slice (row) in the
// epipolar plane, and g, the centre of its column (gamma, or the offset h of a directional
// light).
void texelRay(vec2 at, out vec3 w, out float g) {
    float alpha = mm.alphaStart + (at.y + 0.5) / mm.slices * mm.alphaSpan;
    w = cos(alpha) * mm.u1 + sin(alpha) * mm.u2;
    g = columnEnd(at.x + 0.5);
}

float rectifiedValue(vec2 at) {
    float rectified = 0.0;
    vec3 w;
    float g;
    texelRay(at, w, g);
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
    vec3 dir = -mm.l * cos(g) + w * sin(g);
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
        rectified = atan(t * sin(g), mm.lightDistance - t * cos(g));
    }
#endif
    return rectified;
}

#if defined(RECTIFY_T)
// T of texel `at`: the spot falloff times the projector colour of its light ray.
vec4 rectifiedLightFactor(vec2 at) {
    vec3 w;
    float g;
    texelRay(at, w, g);
    vec3 dir = -mm.l * cos(g) + w * sin(g);
    return vec4(spotFalloff(dir) * projectorColour(dir), 0.0);
}
#endif

// Texel n of level 1 in `row`: S of columns 2n and 2n + 1, or 2n twice for a lone last column.
vec4 levelOneTexel(float n, float row) {
    float left = rectifiedValue(vec2(2.0 * n, row));
    float right = 2.0 * n + 1.0 < mm.columns ? rectifiedValue(vec2(2.0 * n + 1.0, row)) : left;
    return vec4(left, left, right, right);
}

#if defined(COMPUTE_FORM)
void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (2.0 * float(texel.x) >= mm.columns || float(texel.y) >= mm.slices) {
        return;  // level 1 is ceil(columns / 2) x slices
    }
    imageStore(levelOneImage, texel, levelOneTexel(float(texel.x), float(texel.y)));
#if defined(RECTIFY_T)
    for (int i = 0; i < 2; ++i) {
        ivec2 column = ivec2(2 * texel.x + i, texel.y);
        if (float(column.x) < mm.columns) {
            imageStore(lightFactorImage, column, rectifiedLightFactor(vec2(column)));
        }
    }
#endif
}
#elif defined(RECTIFY_T_ONLY)
void main() {
    lightFactor = rectifiedLightFactor(floor(gl_FragCoord.xy));
}
#else
void main() {
    vec2 at = floor(gl_FragCoord.xy);
    levelOne = levelOneTexel(at.x, at.y);
}
#endif
