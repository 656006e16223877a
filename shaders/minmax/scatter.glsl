// The min-max scattering pass (algorithm.md 6): per pixel, a stackless walk of its row of
// the min-max mipmap, summing lit runs from the prefix-sum tables. The CPU twin, line for
// line, is engine/minmax/traversal_cpu.hpp and minmax_emulator.cpp. Output alpha: 1 for a
// traversed pixel, 2 when the walk hit its bound and was finished by a march, 0 for a pixel
// left to the epipole pass.
#include "common/frame.glsl"
#define SHADOW_NONE 1
#include "common/lighting.glsl"
#include "minmax/minmax.glsl"

layout(set = 0, binding = 3) uniform sampler2D surfaceDistanceMap;
layout(set = 0, binding = 4) uniform sampler2D rectifiedMap;  // S: columns x slices
layout(set = 0, binding = 6) uniform sampler2D atlasOdd;      // levels 1, 3, 5, ...
layout(set = 0, binding = 7) uniform sampler2D atlasEven;     // levels 2, 4, ...
#if !defined(SCATTER_DIRECTIONAL)
layout(set = 0, binding = 8) uniform sampler2D bTable;  // betaTableSize x terms
layout(set = 0, binding = 9) uniform sampler2D pTable;  // (columns+1) x terms, or x slices*terms
#endif

layout(location = 0) out vec4 scatter;

float gRow;
float gSinBeta;
float gBeta;
vec3 gB[kMaxTerms];
vec3 gSum;

float readS(float column) { return texel(rectifiedMap, column, gRow, mm.grid.yx).r; }

vec2 readNode(float level, float index) {
    if (level < 0.5) {
        float s = readS(index);
        return vec2(s, s);
    }
    vec2 size = vec2(mm.tree.y, mm.grid.x);
    float x = mm.levelOffset[int(level)] + index;
    return mod(level, 2.0) > 0.5 ? texel(atlasOdd, x, gRow, size).rg
                                 : texel(atlasEven, x, gRow, size).rg;
}

#if !defined(SCATTER_DIRECTIONAL)
// P_i at continuous column coordinate x (edges at integers, linear between).
vec3 prefix(int i, float x) {
    float width = mm.grid.y + 1.0;
    float y = mm.tree.w > 0.5 ? float(i) * mm.grid.x + gRow : float(i);
    float height = mm.tree.w > 0.5 ? mm.tables.x * mm.grid.x : mm.tables.x;
    float i0 = min(floor(x), width - 2.0);
    float f = x - i0;
    return mix(texel(pTable, i0, y, vec2(width, height)).rgb,
               texel(pTable, i0 + 1.0, y, vec2(width, height)).rgb, f);
}
#endif

// Float expm1: a series where exp(x) - 1 would cancel.
float expm1f(float x) {
    if (abs(x) < 0.1) {
        return x * (1.0 + x * (0.5 + x * (1.0 / 6.0 + x * (1.0 / 24.0 + x / 120.0))));
    }
    return exp(x) - 1.0;
}

void addRun(float a, float b) {
#if defined(SCATTER_DIRECTIONAL)
    float sa = a * mm.grid.z / gSinBeta;
    float sb = b * mm.grid.z / gSinBeta;
    for (int c = 0; c < 3; ++c) {
        float st = frame.sigmaT[c];
        gSum[c] += st > 0.0 ? exp(-st * sa) * -expm1f(-st * (sb - sa)) / st : sb - sa;
    }
#else
    int terms = int(mm.tables.x);
    for (int i = 0; i < kMaxTerms; ++i) {
        if (i >= terms) {
            break;
        }
        gSum += gB[i] * (prefix(i, b) - prefix(i, a));
    }
#endif
}

float gRunStart;
void visit(bool lit, float a) {
    if (lit) {
        if (gRunStart < 0.0) {
            gRunStart = a;
        }
    } else if (gRunStart >= 0.0) {
        addRun(gRunStart, a);
        gRunStart = -1.0;
    }
}

float gC;
float gLevel;
float gSize;
float gEnd;
void climb() {
    for (int k = 0; k < 16; ++k) {
        if (!(gLevel + 1.0 < mm.tree.x && mod(gC, 2.0 * gSize) == 0.0 &&
              gC + 2.0 * gSize <= gEnd)) {
            break;
        }
        gLevel += 1.0;
        gSize *= 2.0;
    }
    for (int k = 0; k < 16; ++k) {
        if (!(gLevel > 0.0 && gC + gSize > gEnd)) {
            break;
        }
        gLevel -= 1.0;
        gSize *= 0.5;
    }
}

void main() {
    vec2 pixel = gl_FragCoord.xy;
    vec3 v = cameraRay(pixel);
    if (marchedPixel(v)) {
        scatter = vec4(0.0);
        return;
    }
    float d = rayLength(v, textureLod(surfaceDistanceMap, pixel * frame.imageSize.zw, 0.0).r);
    float cosBeta = dot(v, mm.l.xyz);
    gSinBeta = length(cross(v, mm.l.xyz));
    gBeta = atan(gSinBeta, cosBeta);
    float alpha = atan(dot(v, mm.u2.xyz), dot(v, mm.u1.xyz));
    gRow = nearestRow(rowCoordinate(alpha));
    float xEnd = clamp(endCoordinate(gSinBeta, cosBeta, d) / mm.grid.z, 0.0, mm.grid.y);
    gEnd = min(floor(xEnd), mm.grid.y - 1.0);

#if !defined(SCATTER_DIRECTIONAL)
    float bSize = mm.tables.w;
    float bc = clamp((gBeta - mm.tables.y) / max(mm.tables.z - mm.tables.y, 1e-30), 0.0, 1.0) *
               (bSize - 1.0);
    float b0 = min(floor(bc), bSize - 2.0);
    float bf = bc - b0;
    int terms = int(mm.tables.x);
    for (int i = 0; i < kMaxTerms; ++i) {
        if (i >= terms) {
            break;
        }
        vec2 size = vec2(bSize, mm.tables.x);
        gB[i] = mix(texel(bTable, b0, float(i), size).rgb, texel(bTable, b0 + 1.0, float(i), size).rgb, bf);
    }
#endif

    gSum = vec3(0.0);
    gRunStart = -1.0;
    gC = 0.0;
    gLevel = 0.0;
    gSize = 1.0;
    climb();
    int maxIterations = int(mm.march.z);
    for (int it = 0; it < kMaxTraversal; ++it) {
        if (it >= maxIterations || !(gC < gEnd)) {
            break;
        }
        vec2 node = readNode(gLevel, floor(gC / gSize));
        if (node.x > gBeta || node.y <= gBeta) {
            visit(node.x > gBeta, gC);
            gC += gSize;
            climb();
        } else {
            gLevel -= 1.0;
            gSize *= 0.5;
        }
    }
    // The last column whose centre is not beyond the ray's end: a ray ending on a lit surface
    // is lit up to its end, but the light ray through its end column's centre can pass beyond
    // that point and be shadowed (engine/minmax/traversal_cpu.hpp).
    float cLast = max(floor(xEnd - 0.5), 0.0);
    float status = 1.0;
    if (gC < gEnd) {
        status = 2.0;
        float steps = mm.march.w;
        float q = ceil((gEnd + 1.0 - gC) / steps);
        for (int m = 0; m < 4096; ++m) {
            float a = gC + float(m) * q;
            if (float(m) >= steps || !(a < xEnd)) {
                break;
            }
            visit(readS(min(a + floor(0.5 * q), cLast)) > gBeta, a);
        }
    } else if (xEnd > gEnd) {
        visit(readS(cLast) > gBeta, gEnd);
    }
    if (gRunStart >= 0.0) {
        addRun(gRunStart, xEnd);
    }
#if defined(SCATTER_DIRECTIONAL)
    vec3 radiance = frame.sigmaS.rgb * henyeyGreenstein(cosBeta, frame.sigmaS.w) * frame.lightIntensity.rgb * gSum;
#else
    vec3 radiance = gSum / (mm.l.w * gSinBeta);
#endif
    scatter = vec4(radiance, status);
}
