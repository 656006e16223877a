#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of the min-max tree (algorithm.md 6): every level of one row in one workgroup,
// instead of one fragment pass per level and a merge (minmax_level.frag, minmax_merge.frag).
// Reads level 1 (S two columns a texel, written by rectify) from the tree atlas and writes
// levels 2 .. levels-1 into it, at the origins of engine/passes/minmax/tree_atlas.hpp: texel
// n of level k holds nodes 2n and 2n+1 of level k-1, each the merge of its texel's halves,
// the last texel above an odd width copying its lone child into both halves (as the fragment
// form). Each invocation builds the first kBlockLevels levels above level 1 of blocks of
// 2^kBlockLevels level-1 nodes in a local array (no barrier); the blocks' roots meet in
// workgroup memory, where one invocation builds the levels above. On lavapipe a barrier is
// what a workgroup pays for (its invocations are switched one by one): 256 invocations a row
// and a barrier a level measured 34 ms on colonnade at 512x512, this 11 ms or less.
#include "common/frame.glsl"
#include "minmax/minmax.glsl"
#include "minmax/tree_node.glsl"

const uint kThreads = 64;
const uint kBlockLevels = 4;
const uint kBlock = 16;  // 2^kBlockLevels nodes of level 1
layout(local_size_x = 64) in;
layout(set = 0, binding = 6, rgba32f) uniform image2D treeImage;

// Level 1 + kBlockLevels has at most 128 nodes (columns <= 4096); the levels above ping-pong.
shared vec2 roots[2][128];

void main() {
    uint row = gl_WorkGroupID.x;
    uint width1 = (uint(mm.columns) + 1u) / 2u;  // nodes (texels) of level 1
    uint levels = uint(mm.levels);              // >= 3: texel levels 1 .. levels-1
    uint thread = gl_LocalInvocationID.x;
    uint blocks = (width1 + kBlock - 1u) / kBlock;
    uint blockLevels = min(kBlockLevels, levels - 2u);
    for (uint block = thread; block < blocks; block += kThreads) {
        // (Unrolling these loops, so that `node` is indexed by constants, measured slower on
        // lavapipe: 18 against 11 ms on colonnade at 512x512.)
        vec2 node[kBlock];
        for (uint i = 0u; i < kBlock; ++i) {
            uint n = min(block * kBlock + i, width1 - 1u);
            node[i] = nodeOf(imageLoad(treeImage, ivec2(n, row)));  // level 1 starts at x = 0
        }
        uint width = width1;  // of the level below
        float inverseSize = 0.5;
        for (uint level = 2u; level <= blockLevels + 1u; ++level) {
            uint nodes = (width + 1u) / 2u;
            inverseSize *= 0.5;
            ivec2 origin = ivec2(levelOrigin(inverseSize)) + ivec2(0, int(row));
            uint count = kBlock >> (level - 1u);  // this block's nodes at this level
            for (uint i = 0u; i < kBlock / 2u; ++i) {
                if (i >= count) {
                    break;
                }
                uint n = block * count + i;
                vec2 left = node[2u * i];
                vec2 right = 2u * n + 1u < width ? node[2u * i + 1u] : left;
                node[i] = mergeNodes(left, right);
                if (n < nodes) {
                    imageStore(treeImage, origin + ivec2(n, 0), vec4(left, right));
                }
            }
            width = nodes;
        }
        roots[0][block] = node[0];
    }
    barrier();
    // The levels above the blocks, from their roots: at most 127 merges, by one invocation
    // (one barrier in all; a barrier a level with the work spread measured slower).
    if (thread != 0u) {
        return;
    }
    uint width = blocks;  // nodes of level blockLevels + 1
    float inverseSize = 1.0 / float(2u << blockLevels);
    uint from = 0u;
    for (uint level = blockLevels + 2u; level < levels; ++level) {
        uint nodes = (width + 1u) / 2u;
        inverseSize *= 0.5;
        ivec2 origin = ivec2(levelOrigin(inverseSize)) + ivec2(0, int(row));
        for (uint n = 0u; n < nodes; ++n) {
            vec2 left = roots[from][2u * n];
            vec2 right = 2u * n + 1u < width ? roots[from][2u * n + 1u] : left;
            roots[1u - from][n] = mergeNodes(left, right);
            imageStore(treeImage, origin + ivec2(n, 0), vec4(left, right));
        }
        from = 1u - from;
        width = nodes;
    }
}
