// The min-max scattering pass (algorithm.md 6): per pixel, a stackless walk of its row of
// the min-max mipmap, summing lit runs from the prefix-sum tables. The CPU twin, line for
// line, is engine/minmax/traversal_cpu.hpp and minmax_emulator.cpp. Output alpha: 1 for a
// traversed pixel, 2 when the walk hit its bound and was finished by a march, 0 for a pixel
// left to the epipole pass.
#extension GL_EXT_control_flow_attributes : require
#include "common/frame.glsl"
#define SHADOW_NONE 1
#include "common/lighting.glsl"
#include "minmax/minmax.glsl"

layout(set = 0, binding = 3) uniform sampler2D surfaceDistanceMap;
layout(set = 0, binding = 4) uniform sampler2D tree;  // S and every level (tree_atlas.hpp)
#if !defined(SCATTER_DIRECTIONAL)
// Four terms a texel (engine/passes/minmax/gpu_tables.hpp): lane group (c, g) is row
// c * groups + g of B and of P; the per-row P of a spot light repeat that per slice.
layout(set = 0, binding = 8) uniform sampler2D bTable;  // betaTableSize x kernel lane groups
layout(set = 0, binding = 9) uniform sampler2D pTable;  // (columns+1) x lane groups (x slices)
#endif

layout(location = 0) out vec4 scatter;

// The lane-group loops, unrolled: all 12 groups (3 channels of 4), or one with ONE_LANE_GROUP
// (grey sigma_t and light, up to 4 terms: every shipped scene but the projector). The smaller
// variant keeps the code in the walk's loop small, which lavapipe runs faster.
#if defined(ONE_LANE_GROUP)
const int kChannelLoop = 1;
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

// Node `index` of the level whose nodes span `size` = 2^level columns.
// `inverseSize` = 1 / size, exact for a power of two: products instead of divisions in the
// walk's loop (and the atlas's inverse size from the uniforms: at texel centres the rounding
// of a product cannot change the texel).
vec2 readNode(float size, float inverseSize, float index) {
    vec2 origin = size > 1.5
                      ? vec2(mm.treeLayout.x - mm.treeLayout.y * inverseSize, mm.treeLayout.z)
                      : vec2(0.0);
    vec2 at = vec2(origin.x + index, origin.y + gRow) + 0.5;
    return textureLod(tree, at * mm.inverseAtlas.xy, 0.0).rg;
}

float readS(float column) { return readNode(1.0, 1.0, column).r; }

#if !defined(SCATTER_DIRECTIONAL)
vec2 pSize() {
    float rows = mm.lanes.y * mm.lanes.x * (mm.tree.w > 0.5 ? mm.grid.x : 1.0);
    return vec2(mm.tree.w > 0.5 ? mm.prefix.y : mm.grid.y + 1.0, rows);
}

// P of table row y at continuous column coordinate x: texel i holds column edge
// min(i k, columns) (k = mm.prefix.x; 1 for every table but a spot falloff's per-row sums),
// linear between.
vec4 prefix(float y, float x) {
    vec2 size = pSize();
    float k = mm.tree.w > 0.5 ? mm.prefix.x : 1.0;
    float i0 = min(floor(x / k), size.x - 2.0);
    float e0 = i0 * k;
    float f = (x - e0) / (min(e0 + k, mm.grid.y) - e0);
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
// and are read outside the walk's loop (below). Directional lights integrate each run in
// closed form instead: no tables.
bool gOpen;  // a lit run is open
#if defined(SCATTER_DIRECTIONAL)
float gRunStart;

void addRun(float a, float b) {
    float sa = a * mm.grid.z / gSinBeta;
    float sb = b * mm.grid.z / gSinBeta;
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
    float lane = float(c) * mm.lanes.x + float(g);
    return mm.tree.w > 0.5 ? lane * mm.grid.x + gRow : lane;
}

// Constant trip counts, unrolled: every array index is then a constant, which keeps the
// arrays in registers (a dynamic index makes lavapipe gather from memory, per lane).
// Column edge x: one exact texel, or two in a strided table (the branch is uniform).
void addEdge(float x, float sign) {
    bool strided = mm.tree.w > 0.5 && mm.prefix.x > 1.5;
    vec2 size = pSize();
    [[unroll]] for (int c = 0; c < kChannelLoop; ++c) {
        [[unroll]] for (int g = 0; g < kGroupLoop; ++g) {
            if (float(c) < mm.lanes.y && float(g) < mm.lanes.x) {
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
            if (float(c) < mm.lanes.y && float(g) < mm.lanes.x) {
                gAcc[c * kMaxGroups + g] += prefix(laneRow(c, g), xEnd);
            }
        }
    }
}

// gSum[c] = sum over lane groups of B . accumulated P.
void sumLanes() {
    bool kernelPerChannel = mm.lanes.z > 1.5;
    [[unroll]] for (int c = 0; c < kChannelLoop; ++c) {
        [[unroll]] for (int g = 0; g < kGroupLoop; ++g) {
            if (float(c) < mm.lanes.y && float(g) < mm.lanes.x) {
                vec4 b = kernelPerChannel ? gB[c * kMaxGroups + g] : gB[g];
                gSum[c] += dot(b, gAcc[c * kMaxGroups + g]);
            }
        }
    }
}
#endif

// A stretch from column edge a on, lit or not: the edge where a run opens or closes, or -1.
float edgeOf(bool lit, float a) {
    if (lit == gOpen) {
        return -1.0;
    }
    gOpen = lit;
    return a;
}

// Edges wait in registers, eight at most, and are read outside the walk's loop, all pixels of
// a SIMD group together: reading each at once cost a round of reads in every iteration in
// which any one pixel of the group met an edge, and the reads' code inside the loop slowed
// every iteration (lavapipe: 143 -> 105 ms on colonnade at 512x512). Edges alternate open (-)
// and close (+), the first one opening; the buffer is emptied only when full (8, an even
// count) or at the end, so an edge's sign is its slot's parity. A directional light's runs
// wait the same way: their closed form (three exponentials) kept out of the loop.
const float kEdgeSlots = 8.0;
vec4 gEdgesLow;
vec4 gEdgesHigh;
float gEdges;

void meetEdge(float x) {
    gEdgesLow = mix(gEdgesLow, vec4(x), equal(vec4(gEdges), vec4(0.0, 1.0, 2.0, 3.0)));
    gEdgesHigh = mix(gEdgesHigh, vec4(x), equal(vec4(gEdges), vec4(4.0, 5.0, 6.0, 7.0)));
    gEdges += 1.0;
}

bool edgesFull() { return gEdges >= kEdgeSlots; }

void readWaitingEdges() {
    for (int k = 0; k < int(kEdgeSlots); ++k) {
        if (float(k) >= gEdges) {
            break;
        }
        vec4 low = vec4(equal(vec4(float(k)), vec4(0.0, 1.0, 2.0, 3.0)));
        vec4 high = vec4(equal(vec4(float(k)), vec4(4.0, 5.0, 6.0, 7.0)));
        float x = dot(gEdgesLow, low) + dot(gEdgesHigh, high);
        addEdge(x, mod(float(k), 2.0) < 0.5 ? -1.0 : 1.0);
    }
    gEdges = 0.0;
}

float gC;
float gLevel;
float gSize;
float gInverseSize;  // 1 / gSize
float gEnd;
void climb() {
    for (int k = 0; k < 16; ++k) {
        if (!(gLevel + 1.0 < mm.tree.x && fract(gC * 0.5 * gInverseSize) == 0.0 &&
              gC + 2.0 * gSize <= gEnd)) {
            break;
        }
        gLevel += 1.0;
        gSize *= 2.0;
        gInverseSize *= 0.5;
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
    vec2 bSizes = vec2(bSize, mm.lanes.z * mm.lanes.x);
    [[unroll]] for (int c = 0; c < kChannelLoop; ++c) {
        [[unroll]] for (int g = 0; g < kGroupLoop; ++g) {
            if (float(c) < mm.lanes.z && float(g) < mm.lanes.x) {
                float row = float(c) * mm.lanes.x + float(g);
                gB[c * kMaxGroups + g] =
                    mix(texel(bTable, b0, row, bSizes), texel(bTable, b0 + 1.0, row, bSizes), bf);
            }
        }
    }
#endif

    gSum = vec3(0.0);
    gOpen = false;
    gEdges = 0.0;
    gEdgesLow = vec4(0.0);
    gEdgesHigh = vec4(0.0);
#if !defined(SCATTER_DIRECTIONAL)
    [[unroll]] for (int q = 0; q < kChannelLoop * kMaxGroups; ++q) {
        gAcc[q] = vec4(0.0);
    }
#endif
    gC = 0.0;
    gLevel = 0.0;
    gSize = 1.0;
    gInverseSize = 1.0;
    climb();
    bool covered = false;
    int maxIterations = int(mm.march.z);
    int it = 0;
    // The walk, in rounds that end when eight edges wait: the loop that reads the tree holds
    // no table reads.
    for (int round = 0; round < kMaxTraversal; ++round) {
        for (int step = 0; step < kMaxTraversal; ++step) {
            if (it >= maxIterations || !(gC < gEnd) || edgesFull()) {
                break;
            }
            ++it;
            vec2 node = readNode(gSize, gInverseSize, floor(gC * gInverseSize));
            float edge = -1.0;
            if (node.x > gBeta || node.y <= gBeta) {
                edge = edgeOf(node.x > gBeta, gC);
                if (gC + gSize > gEnd) {
                    covered = true;  // the node holds the rest of the ray (traversal_cpu.hpp)
                    gC = gEnd;
                } else {
                    gC += gSize;
                    climb();
                }
            } else {
                gLevel -= 1.0;
                gSize *= 0.5;
                gInverseSize *= 2.0;
            }
            if (edge >= 0.0) {
                meetEdge(edge);
            }
        }
        if (!edgesFull()) {
            break;
        }
        readWaitingEdges();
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
            float edge = edgeOf(readS(min(a + floor(0.5 * q), cLast)) > gBeta, a);
            if (edge >= 0.0) {
                if (edgesFull()) {
                    readWaitingEdges();
                }
                meetEdge(edge);
            }
        }
    } else if (!covered && xEnd > gEnd) {
        float edge = edgeOf(readS(cLast) > gBeta, gEnd);
        if (edge >= 0.0) {
            if (edgesFull()) {
                readWaitingEdges();
            }
            meetEdge(edge);
        }
    }
    readWaitingEdges();
    if (gOpen) {
        closeAtEnd(xEnd);
    }
#if defined(SCATTER_DIRECTIONAL)
    vec3 radiance = frame.sigmaS.rgb * henyeyGreenstein(cosBeta, frame.sigmaS.w) * frame.lightIntensity.rgb * gSum;
#else
    sumLanes();
    vec3 sums = mm.lanes.y > 1.5 ? gSum : gSum.xxx;
    vec3 radiance = mm.scale.rgb * sums / (mm.l.w * gSinBeta);
#endif
    scatter = vec4(radiance, status);
}
