// The min-max scattering pass (algorithm.md 6): per pixel, a stackless walk of its row of
// the min-max mipmap, summing lit runs from the prefix-sum tables. The CPU twin, line for
// line, is engine/minmax/traversal_cpu.hpp and minmax_emulator.cpp. Output alpha: 1 for a
// traversed pixel, 2 when the walk hit its bound and was finished by a march, 0 for a pixel
// left to the epipole pass. Both forms run minmaxScatter per pixel: the fragment form writes
// a colour attachment, the compute form (COMPUTE_FORM) a storage image from 8x8 groups.
#extension GL_EXT_control_flow_attributes : require
#include "common/frame.glsl"
#define SHADOW_NONE 1
#include "common/lighting.glsl"
#include "minmax/minmax.glsl"

layout(set = 0, binding = 3) uniform sampler2D surfaceDistanceMap;
layout(set = 0, binding = 4) uniform sampler2D tree;  // every level above S (tree_atlas.hpp)
#include "minmax/lit_runs.glsl"


// Texel `index` of the level whose nodes span `size` = 2^k columns, k >= 1: the two children
// of node `index`, (minLeft, maxLeft, minRight, maxRight) (tree_atlas.hpp).
// `inverseSize` = 1 / size, exact for a power of two: products instead of divisions in the
// walk's loop (and the atlas's inverse size from the uniforms: at texel centres the rounding
// of a product cannot change the texel).
vec4 readTexel(float inverseSize, float index) {
    vec2 origin = levelOrigin(inverseSize);
#if defined(COMPUTE_FORM)
    // Compute may fetch a texel by its integer address: no normalised coordinate to build and
    // no filter (the DX9 profile has neither texelFetch nor integer addresses).
    return texelFetch(tree, ivec2(origin.x + index, origin.y + gRow), 0);
#else
    vec2 at = vec2(origin.x + index, origin.y + gRow) + 0.5;
    return textureLod(tree, at * mm.inverseAtlas, 0.0);
#endif
}

// S of a column: a half of its level-1 texel (columns 2n and 2n + 1).
float readS(float column) {
    float pair = floor(column * 0.5);
    vec4 texel = readTexel(0.5, pair);
    return column - 2.0 * pair < 0.5 ? texel.r : texel.b;
}

bool gOpen;  // a lit run is open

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
// and close (+), the first one opening. An iteration of the walk can meet two edges (a node
// and its sibling, from one texel), so its loop stops with seven or eight waiting; the
// buffer is also emptied at the end, so an edge's sign is the parity of its slot plus that of
// the edges emptied before it (gEmptied). A directional light's runs wait the same way: their
// closed form (three exponentials) kept out of the loop.
const float kEdgeSlots = 8.0;
vec4 gEdgesLow;
vec4 gEdgesHigh;
float gEdges;
float gEmptied;  // parity of the edges read before those waiting: 0 or 1

void meetEdge(float x) {
    gEdgesLow = mix(gEdgesLow, vec4(x), equal(vec4(gEdges), vec4(0.0, 1.0, 2.0, 3.0)));
    gEdgesHigh = mix(gEdgesHigh, vec4(x), equal(vec4(gEdges), vec4(4.0, 5.0, 6.0, 7.0)));
    gEdges += 1.0;
}

bool edgesFull() { return gEdges >= kEdgeSlots; }
// Room for the two edges of one iteration of the walk.
bool roomForTwo() { return gEdges < kEdgeSlots - 1.0; }

void readWaitingEdges() {
    for (int k = 0; k < int(kEdgeSlots); ++k) {
        if (float(k) >= gEdges) {
            break;
        }
        vec4 low = vec4(equal(vec4(float(k)), vec4(0.0, 1.0, 2.0, 3.0)));
        vec4 high = vec4(equal(vec4(float(k)), vec4(4.0, 5.0, 6.0, 7.0)));
        float x = dot(gEdgesLow, low) + dot(gEdgesHigh, high);
        addEdge(x, mod(float(k) + gEmptied, 2.0) < 0.5 ? -1.0 : 1.0);
    }
    gEmptied = mod(gEmptied + gEdges, 2.0);
    gEdges = 0.0;
}

float gC;
float gLevel;
float gSize;
float gInverseSize;  // 1 / gSize
float gEnd;
bool gCovered;  // a uniform node held the rest of the ray (traversal_cpu.hpp)
void climb() {
    for (int k = 0; k < 16; ++k) {
        if (!(gLevel + 1.0 < mm.levels && fract(gC * 0.5 * gInverseSize) == 0.0 &&
              gC + 2.0 * gSize <= gEnd)) {
            break;
        }
        gLevel += 1.0;
        gSize *= 2.0;
        gInverseSize *= 0.5;
    }
}

// The node at gC on level gLevel, (min, max): passed when lit or shadowed all through (its
// edge, if it opens or closes a run, in `edge`, else -1), descended when mixed. True when passed.
bool stepNode(vec2 node, out float edge) {
    edge = -1.0;
    if (node.x > gBeta || node.y <= gBeta) {
        edge = edgeOf(node.x > gBeta, gC);
        if (gC + gSize > gEnd) {
            gCovered = true;  // the node holds the rest of the ray
            gC = gEnd;
        } else {
            gC += gSize;
        }
        return true;
    }
    gLevel -= 1.0;
    gSize *= 0.5;
    gInverseSize *= 2.0;
    return false;
}

// The surface distance at a pixel centre (0: no surface).
float surfaceDistanceAt(vec2 pixel) {
    return textureLod(surfaceDistanceMap, pixel * frame.imageSize.zw, 0.0).r;
}

// The walk of camera ray v, which meets a surface at `surfaceDistance` (0: none): (its
// in-scattered radiance, its status: 1 traversed, 2 bound hit and finished by a march); the
// ray's end x_end as a column coordinate in `xEnd`.
vec4 minmaxWalk(vec3 v, float surfaceDistance, out float xEnd) {
    float cosBeta;
    xEnd = beginRay(v, surfaceDistance, cosBeta);
    gEnd = min(floor(xEnd), mm.columns - 1.0);

    loadKernel();
    clearSums();
    gOpen = false;
    gEdges = 0.0;
    gEmptied = 0.0;
    gEdgesLow = vec4(0.0);
    gEdgesHigh = vec4(0.0);
    gC = 0.0;
    gLevel = 0.0;
    gSize = 1.0;
    gInverseSize = 1.0;
    gCovered = false;
    climb();
    int maxIterations = int(mm.maxIterations);
    int it = 0;  // nodes visited: the bound counts nodes, two of which one read may give
    // The walk, in rounds that end when seven or eight edges wait: the loop that reads the
    // tree holds no table reads. Each iteration reads the texel of the node's parent: the node
    // and its sibling. A left child passed is followed by its right sibling (a step after a
    // left child never climbs), from the same texel.
    for (int round = 0; round < kMaxTraversal; ++round) {
        for (int step = 0; step < kMaxTraversal; ++step) {
            if (it >= maxIterations || !(gC < gEnd) || !roomForTwo()) {
                break;
            }
            ++it;
            float index = floor(gC * gInverseSize);
            float parent = floor(index * 0.5);
            vec4 pair = readTexel(0.5 * gInverseSize, parent);
            bool left = index - 2.0 * parent < 0.5;
            float edge;
            float siblingEdge = -1.0;
            bool passed = stepNode(left ? pair.xy : pair.zw, edge);
            if (passed && left && gC < gEnd && it < maxIterations) {
                ++it;
                passed = stepNode(pair.zw, siblingEdge);
            }
            if (passed) {
                climb();
            }
            if (edge >= 0.0) {
                meetEdge(edge);
            }
            if (siblingEdge >= 0.0) {
                meetEdge(siblingEdge);
            }
        }
        if (roomForTwo()) {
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
        float steps = mm.fallbackSteps;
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
    } else if (!gCovered && xEnd > gEnd) {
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
    vec3 radiance = scatteredRadiance(cosBeta);
    return vec4(radiance, status);
}

// Whether light reaches the end of the ray that beginRay set up, x_end its result: the
// walk's test of the ray's last column (the one whose centre is not beyond x_end).
bool endLit(float xEnd) {
    return readS(max(floor(xEnd - 0.5), 0.0)) > gBeta;
}

// A pixel's walk, or 0 for a pixel left to the epipole pass.
vec4 minmaxScatter(vec2 pixel) {
    vec3 v = cameraRay(pixel);
    if (marchedPixel(v)) {
        return vec4(0.0);
    }
    float xEnd;
    return minmaxWalk(v, surfaceDistanceAt(pixel), xEnd);
}

// Epipolar sampling's two passes (ray_samples.glsl): the walk at the samples (RAY_SAMPLES),
// and per pixel the samples' value or its own walk (SAMPLED_SCATTER); else a walk per pixel.
#if defined(RAY_SAMPLES) || defined(SAMPLED_SCATTER)
#include "minmax/ray_samples.glsl"
#else
#define PIXEL_VALUE minmaxScatter
#endif
#if defined(PIXEL_VALUE)
#include "common/pixel_main.glsl"
#endif
