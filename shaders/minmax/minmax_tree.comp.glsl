#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of the min-max tree (algorithm.md 6): every level of one row in one workgroup,
// instead of one fragment pass per level and a merge (minmax_level.frag, minmax_merge.frag).
// Reads level 0 (S, written by rectify) from the tree atlas and writes levels 1 .. levels-1
// into it, at the origins of engine/passes/minmax/tree_atlas.hpp; node n of level k merges
// children 2n and 2n+1 of level k-1, the last node of an odd-width level copying its lone
// child (as the fragment form). Each invocation builds the first kBlockLevels levels of
// blocks of 2^kBlockLevels columns in a local array (no barrier); the blocks' roots meet in
// workgroup memory, where one invocation builds the levels above. On lavapipe a barrier is
// what a workgroup pays for (its invocations are switched one by one): 256 invocations a row
// and a barrier a level measured 34 ms on colonnade at 512x512, this 11 ms or less.
#include "common/frame.glsl"
#include "minmax/minmax.glsl"
#include "minmax/tree_node.glsl"

const uint kThreads = 64;
const uint kBlockLevels = 4;
const uint kBlock = 16;  // 2^kBlockLevels columns
layout(local_size_x = 64) in;
layout(set = 0, binding = 6, rg32f) uniform image2D treeImage;

// Level kBlockLevels has at most 256 nodes (columns <= 4095); the levels above ping-pong.
shared vec2 roots[2][256];

void main() {
    uint row = gl_WorkGroupID.x;
    uint columns = uint(mm.columns);
    uint levels = uint(mm.levels);
    uint thread = gl_LocalInvocationID.x;
    uint blocks = (columns + kBlock - 1u) / kBlock;
    uint blockLevels = min(kBlockLevels, levels - 1u);
    for (uint block = thread; block < blocks; block += kThreads) {
        // (Unrolling these loops, so that `node` is indexed by constants, measured slower on
        // lavapipe: 18 against 11 ms on colonnade at 512x512.)
        vec2 node[kBlock];
        for (uint i = 0u; i < kBlock; ++i) {
            uint column = min(block * kBlock + i, columns - 1u);
            node[i] = imageLoad(treeImage, ivec2(column, row)).rg;
        }
        uint width = columns;  // of the level below
        float size = 1.0;
        float inverseSize = 1.0;
        for (uint level = 1u; level <= blockLevels; ++level) {
            uint nodes = (width + 1u) / 2u;
            size *= 2.0;
            inverseSize *= 0.5;
            ivec2 origin = ivec2(levelOrigin(size, inverseSize)) + ivec2(0, int(row));
            uint count = kBlock >> level;  // this block's nodes at this level
            for (uint i = 0u; i < kBlock / 2u; ++i) {
                if (i >= count) {
                    break;
                }
                uint n = block * count + i;
                vec2 left = node[2u * i];
                vec2 right = 2u * n + 1u < width ? node[2u * i + 1u] : left;
                node[i] = mergeNodes(left, right);
                if (n < nodes) {
                    imageStore(treeImage, origin + ivec2(n, 0), vec4(node[i], 0.0, 0.0));
                }
            }
            width = nodes;
        }
        roots[0][block] = node[0];
    }
    barrier();
    // The levels above the blocks, from their roots: at most 255 merges, by one invocation
    // (one barrier in all; a barrier a level with the work spread measured slower).
    if (thread != 0u) {
        return;
    }
    uint width = (columns + kBlock - 1u) / kBlock;  // nodes of level blockLevels
    float size = float(1u << blockLevels);
    float inverseSize = 1.0 / size;
    uint from = 0u;
    for (uint level = blockLevels + 1u; level < levels; ++level) {
        uint nodes = (width + 1u) / 2u;
        size *= 2.0;
        inverseSize *= 0.5;
        ivec2 origin = ivec2(levelOrigin(size, inverseSize)) + ivec2(0, int(row));
        for (uint n = 0u; n < nodes; ++n) {
            vec2 left = roots[from][2u * n];
            vec2 right = 2u * n + 1u < width ? roots[from][2u * n + 1u] : left;
            vec2 merged = mergeNodes(left, right);
            roots[1u - from][n] = merged;
            imageStore(treeImage, origin + ivec2(n, 0), vec4(merged, 0.0, 0.0));
        }
        from = 1u - from;
        width = nodes;
    }
}
