// Epipolar sampling's two passes (minmax::RaySampleGrid, engine/minmax/ray_samples.hpp), from
// scatter.glsl, whose walk they run. With RAY_SAMPLES, "minmax ray samples": texel (i, j) of
// the mm.sampleColumns x slices image is the camera ray at beta = sampleBetaStart + i *
// sampleBetaStep in tree row j's epipolar plane (alpha at the row's centre), walked to the
// surface it meets on screen. Its RGB is the walk's radiance times sampleWeight; its alpha the
// ray's length, negated when the ray's end is shadowed, and 0 where no pixel may use it (a ray
// left to the epipole pass, behind the camera, off screen by more than mm.sampleMargin pixels,
// or whose walk hit its bound). With SAMPLED_SCATTER, "minmax scatter": a pixel takes the two
// samples of its row around its beta, linear in beta, when their lengths interpolated are its
// own within mm.sampleTolerance and their ends' light is its end's (fromSamples); otherwise
// it walks its own ray, in this pass in the compute form and in the next ("minmax edge
// walks") in the fragment form.

// What the samples interpolate is the radiance times this factor of the ray's beta: the
// factor of the radiance that the ray's angle alone sets and that is steep near the epipole
// (a point or spot light's 1 / (D sin beta), a directional light's phase function), so that
// the interpolation follows only the lit runs' share, which varies slowly along a slice.
float sampleWeight(vec3 v) {
#if defined(SCATTER_DIRECTIONAL)
    return 1.0 / max(henyeyGreenstein(dot(v, mm.l), frame.sigmaS.w), 1e-30);
#else
    return length(cross(v, mm.l));
#endif
}

#if defined(RAY_SAMPLES)
// Pixel coordinates (x, y) of direction v, the inverse of cameraRay, and its depth along the
// camera's forward axis (<= 0: behind the camera).
vec3 projectRay(vec3 v) {
    float z = dot(v, frame.cameraForward.xyz);
    float tanHalf = frame.cameraForward.w;
    vec2 ndc = vec2(dot(v, frame.cameraRight.xyz) / (tanHalf * frame.cameraRight.w),
                    dot(v, frame.cameraUp.xyz) / tanHalf) / max(z, 1e-6);
    return vec3((ndc.x + 1.0) * 0.5 * frame.imageSize.x, (1.0 - ndc.y) * 0.5 * frame.imageSize.y,
                z);
}

// The surface distance at pixel coordinates p, bilinear between the four pixel centres around
// it: a sample's ray passes between pixel centres, and on a surface seen at a grazing angle
// the nearest centre's distance is a pixel's gradient off (colonnade's floor: 0.321% -> 0.297%
// against the walk's 0.278% at 512x512). Where one of the four meets no surface (0), the
// nearest; a sample off screen takes the edge's. An edge among the four gives a length no
// pixel's matches, so the pixels there walk.
float surfaceDistanceBetween(vec2 p) {
    vec2 onScreen = clamp(p, vec2(0.5), frame.imageSize.xy - 0.5);
    vec2 q = onScreen - 0.5;
    vec2 i = min(floor(q), max(frame.imageSize.xy - 2.0, 0.0));
    vec2 f = q - i;
    float a = surfaceDistanceAt(i + vec2(0.5, 0.5));
    float b = surfaceDistanceAt(i + vec2(1.5, 0.5));
    float c = surfaceDistanceAt(i + vec2(0.5, 1.5));
    float d = surfaceDistanceAt(i + vec2(1.5, 1.5));
    if (!(min(min(a, b), min(c, d)) > 0.0)) {
        return surfaceDistanceAt(onScreen);
    }
    return mix(mix(a, b, f.x), mix(c, d, f.x), f.y);
}

vec4 raySample(vec2 centre) {
    float alpha = mm.alphaStart + centre.y / mm.slices * mm.alphaSpan;
    float beta = mm.sampleBetaStart + (centre.x - 0.5) * mm.sampleBetaStep;
    vec3 v = cos(beta) * mm.l + sin(beta) * (cos(alpha) * mm.u1 + sin(alpha) * mm.u2);
    vec3 p = projectRay(v);
    if (!(p.z > 0.0) || any(lessThan(p.xy, vec2(-mm.sampleMargin))) ||
        any(greaterThan(p.xy, frame.imageSize.xy + mm.sampleMargin)) || marchedPixel(v)) {
        return vec4(0.0);
    }
    float surface = surfaceDistanceBetween(p.xy);
    float xEnd;
    vec4 walked = minmaxWalk(v, surface, xEnd);
    if (walked.a > 1.5) {
        return vec4(0.0);  // the walk hit its bound: the pixels around walk their own rays
    }
    float d = rayLength(v, surface);
    return vec4(walked.rgb * sampleWeight(v), endLit(xEnd) ? d : -d);
}

#define PIXEL_VALUE raySample
#define PIXEL_EXTENT vec2(mm.sampleColumns, mm.slices)
#else
layout(set = 0, binding = 7) uniform sampler2D raySamples;

// The pixel's value from the samples, or false when they cannot serve it: the pixel's surface
// must lie on the line between the two samples' (its length theirs interpolated, within the
// tolerance): a smooth surface at a grazing angle passes, an edge between them does not, nor
// does an unusable sample (length 0). A pixel left to the epipole pass is served with 0.
bool fromSamples(vec2 pixel, out vec4 value) {
    value = vec4(0.0);
    vec3 v = cameraRay(pixel);
    if (marchedPixel(v)) {
        return true;
    }
    float surface = surfaceDistanceAt(pixel);
    float cosBeta;
    float xEnd = beginRay(v, surface, cosBeta);
    float d = rayLength(v, surface);
    float x = clamp((gBeta - mm.sampleBetaStart) / mm.sampleBetaStep, 0.0, mm.sampleColumns - 1.0);
    float i0 = min(floor(x), mm.sampleColumns - 2.0);
    vec2 size = vec2(mm.sampleColumns, mm.slices);
    vec4 a = texel(raySamples, i0, gRow, size);
    vec4 b = texel(raySamples, i0 + 1.0, gRow, size);
    float f = x - i0;
    float da = abs(a.w);
    float db = abs(b.w);
    if (!(abs(mix(da, db, f) - d) <= mm.sampleTolerance * d && min(da, db) > 0.0)) {
        return false;
    }
    // A shadow edge crossing the surface between them: the in-scattering bends at the ray's
    // end where the end crosses the edge, which the line between the samples does not follow.
    float lit = endLit(xEnd) ? 1.0 : -1.0;
    if (!(a.w * lit > 0.0 && b.w * lit > 0.0)) {
        return false;
    }
    value = vec4(mix(a.rgb, b.rgb, f) / sampleWeight(v), 1.0);
    return true;
}

#if defined(COMPUTE_FORM)
// The pixels the samples do not serve walk after the group has sorted them to its first
// invocations: a SIMD batch runs as long as its longest lane, and these pixels sit on edges,
// a few in a batch, so walking them in place cost most batches of a group a whole walk
// (window_room at 512x512: 3% of the pixels took a quarter of the per-pixel walk's time).
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 6, rgba32f) uniform writeonly image2D scatterImage;
shared uint sWalks;
shared uvec2 sWalk[64];

#include "common/pixel_batches.glsl"

void main() {
    if (gl_LocalInvocationIndex == 0u) {
        sWalks = 0u;
    }
    barrier();
    ivec2 texel = batchTexel();
    if (all(lessThan(vec2(texel), frame.imageSize.xy))) {
        vec4 value;
        if (fromSamples(vec2(texel) + 0.5, value)) {
            imageStore(scatterImage, texel, value);
        } else {
            sWalk[atomicAdd(sWalks, 1u)] = uvec2(texel);
        }
    }
    barrier();
    if (gl_LocalInvocationIndex < sWalks) {
        ivec2 walked = ivec2(sWalk[gl_LocalInvocationIndex]);
        imageStore(scatterImage, walked, minmaxScatter(vec2(walked) + 0.5));
    }
}
#else
// DX9 has no shared memory. A pixel the samples do not serve is marked in a depth image
// instead (common/pixel_mask.glsl), and "minmax edge walks" walks it under the depth test. A
// walk in place cost every SIMD batch the walk's code, for on lavapipe a branch no lane takes
// still runs, masked (colonnade at 1024x1024: with no pixel walking the pass still took 67
// ms, 21 without the walk's code).
#include "common/pixel_mask.glsl"

layout(location = 0) out vec4 scatter;

void main() {
    vec4 value;
    bool served = fromSamples(gl_FragCoord.xy, value);
    scatter = value;
    gl_FragDepth = served ? kPixelSkipped : kPixelRuns;
}
#endif
#endif
