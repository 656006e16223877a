// Constants of the min-max method for one frame (the block is defined once, for this file and
// engine/passes/minmax/minmax_uniforms.hpp, in minmax/minmax_uniforms.glsl.h), and the
// per-pixel epipolar coordinates of engine/minmax/epipolar_setup.hpp.
#include "minmax/minmax_uniforms.glsl.h"
#define VS_FLOAT(name) float name;
#define VS_VEC2(name) vec2 name;
#define VS_VEC3(name) vec3 name;
layout(set = 0, binding = 5, std140) uniform Minmax {
    VS_MINMAX_UNIFORMS
} mm;
#undef VS_FLOAT
#undef VS_VEC2
#undef VS_VEC3

const float kTwoPi = 6.28318530717959;
const int kMaxTraversal = 65536;  // the fixed loop bound; mm.maxIterations is below it
const int kMaxGroups = 4;       // 16 terms, four a texel
const int kMaxLaneGroups = 12;  // three channels of kMaxGroups

// Exact read of texel (x, y) of a w x h texture: nearest sampling at the texel centre.
vec4 texel(sampler2D t, float x, float y, vec2 size) {
    return textureLod(t, (vec2(x, y) + 0.5) / size, 0.0);
}

// Texel n = 0 of row 0 of tree level k >= 1, whose nodes span `size` = 2^k columns and whose
// texels hold their children (engine/passes/minmax/tree_atlas.hpp); `inverseSize` = 1 / size.
vec2 levelOrigin(float inverseSize) {
    return vec2(mm.treeA - mm.treeB * inverseSize, 0.0);
}

float rowCoordinate(float alpha) {
    float x = mod(alpha - mm.alphaStart, kTwoPi);
    if (mm.fullCircle < 0.5 && x > mm.alphaSpan) {
        x = (x - mm.alphaSpan) < (kTwoPi - x) ? mm.alphaSpan : 0.0;
    }
    return x / mm.alphaSpan * mm.slices;
}

float nearestRow(float rowCoord) {
    float r = floor(rowCoord);
    if (mm.fullCircle > 0.5) {
        r = r - mm.slices * floor(r / mm.slices);
    }
    return clamp(r, 0.0, mm.slices - 1.0);
}

// The row of the tree that camera ray v reads: the nearest to its slice angle alpha.
float rowOf(vec3 v) {
    return nearestRow(rowCoordinate(atan(dot(v, mm.u2), dot(v, mm.u1))));
}

// The end coordinate (gamma or h) at continuous column coordinate x, and its inverse: columns
// are mm.columnWidth wide up to the knee and mm.outerColumnWidth after it
// (minmax::ColumnMapping, engine/minmax/epipolar_setup.hpp).
float columnEnd(float x) {
    return x < mm.kneeColumn ? x * mm.columnWidth
                             : mm.kneeEnd + (x - mm.kneeColumn) * mm.outerColumnWidth;
}

float columnCoordinate(float e) {
    return e < mm.kneeEnd ? e / mm.columnWidth
                          : mm.kneeColumn + (e - mm.kneeEnd) / mm.outerColumnWidth;
}

// gamma_end (point, spot) or h_end (directional) of a ray of length d.
float endCoordinate(float sinBeta, float cosBeta, float d) {
    return mm.directional > 0.5 ? d * sinBeta : atan(d * sinBeta, mm.lightDistance - d * cosBeta);
}

// minmax::tailAttenuationChange (engine/minmax/scattering_tables.hpp): how much the medium's
// attenuation changes over the part of the ray in the last mm.tailGamma of gamma before pi - beta.
float tailAttenuationChange(float sinBeta, float cosBeta, float beta, float gammaFar, float far) {
    if (!(mm.tailGamma > 0.0) || !(3.14159265358979 - beta - gammaFar < mm.tailGamma)) {
        return 0.0;
    }
    float D = mm.lightDistance;
    float sCell = max(0.0, D * cosBeta + D * sinBeta / tan(mm.tailGamma));
    float s = min(sCell, far);
    float pathCell = s + sqrt(max(s * s + D * D - 2.0 * s * D * cosBeta, 0.0));
    float pathFar = far + sqrt(max(far * far + D * D - 2.0 * far * D * cosBeta, 0.0));
    return mm.tailSigmaT * max(0.0, pathFar - pathCell);
}

// Pixels ray-marched instead of traversed: near the epipole or anti-epipole, or with a
// far-plane end coordinate too short for the tables (engine/minmax/README.md).
bool marchedPixel(vec3 v) {
    float cosBeta = dot(v, mm.l);
    float sinBeta = length(cross(v, mm.l));
    float beta = atan(sinBeta, cosBeta);
    if (beta < mm.epipoleAngle || 3.14159265358979 - beta < mm.epipoleAngle) {
        return true;
    }
    float far = frame.cameraPosition.w / max(dot(v, frame.cameraForward.xyz), 1e-6);
    float end = endCoordinate(sinBeta, cosBeta, far);
    return end < mm.shortRay || tailAttenuationChange(sinBeta, cosBeta, beta, end, far) > mm.tailChange;
}
