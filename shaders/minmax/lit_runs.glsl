// The lit runs of a camera ray, summed (algorithm.md 6): for a point or spot light from the
// SVD tables (B at the ray's beta times differences of the prefix sums P along its slice),
// for a directional light in closed form. Shared by the min-max walk (scatter.glsl), which
// adds the runs it finds, and the unshadowed pass (scatter_unshadowed.glsl), whose one run is
// the whole ray. Include after minmax/minmax.glsl and common/frame.glsl; beginRay sets up a
// pixel's ray. The CPU twin is engine/minmax/minmax_emulator.cpp.
#if !defined(SCATTER_DIRECTIONAL)
// Four terms a texel (engine/passes/minmax/gpu_tables.hpp): lane group (c, g) is row
// c * groups + g of B and of P; the per-row P of a spot light repeat that per slice.
layout(set = 0, binding = 8) uniform sampler2D bTable;  // betaTableSize x kernel lane groups
layout(set = 0, binding = 9) uniform sampler2D pTable;  // (columns+1) x lane groups (x slices)
#endif

// The lane-group loops, unrolled: all 12 groups (3 channels of 4), one with ONE_LANE_GROUP
// (grey sigma_t and light, up to 4 terms: every shipped scene but the projector), two with
// TWO_LANE_GROUPS (grey, 5 to 8 terms) or one a channel with THREE_CHANNELS_ONE_GROUP (RGB,
// up to 4 terms: the projector). The smaller variants keep the code that reads the waiting
// edges small, which lavapipe runs faster: it runs the body of a lane group whose uniform
// test fails too, masked. The projector's walks at 512x512 took half the time with the RGB
// variant (ray samples 83 -> 41 ms, edge walks 52 -> 28) as with the 12 groups.
#if defined(ONE_LANE_GROUP)
const int kChannelLoop = 1;
const int kGroupLoop = 1;
#elif defined(TWO_LANE_GROUPS)
const int kChannelLoop = 1;
const int kGroupLoop = 2;
#elif defined(THREE_CHANNELS_ONE_GROUP)
const int kChannelLoop = 3;
const int kGroupLoop = 1;
#else
const int kChannelLoop = 3;
const int kGroupLoop = kMaxGroups;
#endif

float gRow;
float gSinBeta;
float gBeta;
vec4 gB[kMaxLaneGroups];
vec3 gSum;

#if !defined(SCATTER_DIRECTIONAL)
vec2 pSize() {
    float rows = mm.sumChannels * mm.groups * (mm.textured > 0.5 ? mm.slices : 1.0);
    return vec2(mm.textured > 0.5 ? mm.prefixWidth : mm.columns + 1.0, rows);
}

// P of table row y at continuous column coordinate x: texel i holds column edge
// min(i k, columns) (k = mm.prefixStride; 1 for every table but a spot falloff's per-row sums),
// linear between.
vec4 prefix(float y, float x) {
    vec2 size = pSize();
    float k = mm.textured > 0.5 ? mm.prefixStride : 1.0;
    float i0 = min(floor(x / k), size.x - 2.0);
    float e0 = i0 * k;
    float f = (x - e0) / (min(e0 + k, mm.columns) - e0);
    return mix(texel(pTable, i0, y, size), texel(pTable, i0 + 1.0, y, size), f);
}
#endif

// Float expm1: a series where exp(x) - 1 would cancel.
float expm1f(float x) {
    if (abs(x) < 0.1) {
        return x * (1.0 + x * (0.5 + x * (1.0 / 6.0 + x * (1.0 / 24.0 + x / 120.0))));
    }
    return exp(x) - 1.0;
}

// A lit run [a, b] is added as + P(b) - P(a), edge by edge, into one accumulator per lane
// group; B multiplies them once at the end. Every edge the walk meets is a column edge (an
// integer), where P is one exact texel, unless the table keeps every 4th edge (a spot
// falloff's); only the ray's end, x_end, needs P between texels. The edges wait in a buffer
// and are read outside the walk's loop (scatter.glsl). Directional lights integrate each run in
// closed form instead: no tables.
#if defined(SCATTER_DIRECTIONAL)
float gRunStart;

void addRun(float a, float b) {
    float sa = columnEnd(a) / gSinBeta;
    float sb = columnEnd(b) / gSinBeta;
    for (int c = 0; c < 3; ++c) {
        float st = frame.sigmaT[c];
        gSum[c] += st > 0.0 ? exp(-st * sa) * -expm1f(-st * (sb - sa)) / st : sb - sa;
    }
}

// The run opens (sign -1) or closes (sign +1) at column edge x.
void addEdge(float x, float sign) {
    if (sign < 0.0) {
        gRunStart = x;
    } else {
        addRun(gRunStart, x);
    }
}

void closeAtEnd(float xEnd) { addRun(gRunStart, xEnd); }
#else
vec4 gAcc[kMaxLaneGroups];

float laneRow(int c, int g) {
    float lane = float(c) * mm.groups + float(g);
    return mm.textured > 0.5 ? lane * mm.slices + gRow : lane;
}

// Constant trip counts, unrolled: every array index is then a constant, which keeps the
// arrays in registers (a dynamic index makes lavapipe gather from memory, per lane).
// Column edge x: one exact texel, or two in a strided table (the branch is uniform).
void addEdge(float x, float sign) {
    bool strided = mm.textured > 0.5 && mm.prefixStride > 1.5;
    vec2 size = pSize();
    [[unroll]] for (int c = 0; c < kChannelLoop; ++c) {
        [[unroll]] for (int g = 0; g < kGroupLoop; ++g) {
            if (float(c) < mm.sumChannels && float(g) < mm.groups) {
                float y = laneRow(c, g);
                vec4 p = strided ? prefix(y, x) : texel(pTable, x, y, size);
                gAcc[c * kMaxGroups + g] += sign * p;
            }
        }
    }
}

void closeAtEnd(float xEnd) {
    [[unroll]] for (int c = 0; c < kChannelLoop; ++c) {
        [[unroll]] for (int g = 0; g < kGroupLoop; ++g) {
            if (float(c) < mm.sumChannels && float(g) < mm.groups) {
                gAcc[c * kMaxGroups + g] += prefix(laneRow(c, g), xEnd);
            }
        }
    }
}

// gSum[c] = sum over lane groups of B . accumulated P.
void sumLanes() {
    bool kernelPerChannel = mm.kernelChannels > 1.5;
    [[unroll]] for (int c = 0; c < kChannelLoop; ++c) {
        [[unroll]] for (int g = 0; g < kGroupLoop; ++g) {
            if (float(c) < mm.sumChannels && float(g) < mm.groups) {
                vec4 b = kernelPerChannel ? gB[c * kMaxGroups + g] : gB[g];
                gSum[c] += dot(b, gAcc[c * kMaxGroups + g]);
            }
        }
    }
}
#endif

// Sets gRow, gSinBeta and gBeta for the camera ray v that meets a surface at
// `surfaceDistance` (0: none); returns cos beta in `cosBeta` and the ray's end x_end as a
// column coordinate.
float beginRay(vec3 v, float surfaceDistance, out float cosBeta) {
    float d = rayLength(v, surfaceDistance);
    cosBeta = dot(v, mm.l);
    gSinBeta = length(cross(v, mm.l));
    gBeta = atan(gSinBeta, cosBeta);
    gRow = rowOf(v);
    return clamp(columnCoordinate(endCoordinate(gSinBeta, cosBeta, d)), 0.0, mm.columns);
}

// B of this pixel's beta, per lane group, interpolated between the table's rows.
void loadKernel() {
#if !defined(SCATTER_DIRECTIONAL)
    float bSize = mm.betaTableSize;
    float bc = clamp((gBeta - mm.betaStart) / max(mm.betaEnd - mm.betaStart, 1e-30), 0.0, 1.0) *
               (bSize - 1.0);
    float b0 = min(floor(bc), bSize - 2.0);
    float bf = bc - b0;
    vec2 bSizes = vec2(bSize, mm.kernelChannels * mm.groups);
    [[unroll]] for (int c = 0; c < kChannelLoop; ++c) {
        [[unroll]] for (int g = 0; g < kGroupLoop; ++g) {
            if (float(c) < mm.kernelChannels && float(g) < mm.groups) {
                float row = float(c) * mm.groups + float(g);
                gB[c * kMaxGroups + g] =
                    mix(texel(bTable, b0, row, bSizes), texel(bTable, b0 + 1.0, row, bSizes), bf);
            }
        }
    }
#endif
}

void clearSums() {
    gSum = vec3(0.0);
#if !defined(SCATTER_DIRECTIONAL)
    [[unroll]] for (int q = 0; q < kChannelLoop * kMaxGroups; ++q) {
        gAcc[q] = vec4(0.0);
    }
#endif
}

// The in-scattered radiance of the runs added, for a ray at cos beta = `cosBeta`.
vec3 scatteredRadiance(float cosBeta) {
#if defined(SCATTER_DIRECTIONAL)
    return frame.sigmaS.rgb * henyeyGreenstein(cosBeta, frame.sigmaS.w) *
           frame.lightIntensity.rgb * gSum;
#else
    sumLanes();
    vec3 sums = mm.sumChannels > 1.5 ? gSum : gSum.xxx;
    return mm.scale * sums / (mm.lightDistance * gSinBeta);
#endif
}
