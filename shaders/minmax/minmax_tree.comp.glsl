#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of the min-max tree (algorithm.md 6): every level of one row in one workgroup,
// the levels kept in workgroup memory between steps, instead of one fragment pass per level
// and a merge (minmax_level.frag, minmax_merge.frag). Reads level 0 (S, written by rectify)
// from the tree atlas and writes levels 1 .. levels-1 into it, at the origins of
// engine/passes/minmax/tree_atlas.hpp; node n of level k merges children 2n and 2n+1 of level
// k-1, the last node of an odd-width level copying its lone child (as the fragment form).
#include "common/frame.glsl"
#include "minmax/minmax.glsl"
#include "minmax/tree_node.glsl"

const uint kThreads = 256;
layout(local_size_x = 256) in;
layout(set = 0, binding = 6, rg32f) uniform image2D treeImage;

// Level 1 has at most 2048 nodes (columns <= 4095), level 2 at most 1024: odd levels in one
// array, even ones in the other (24 KiB of the 32 KiB Vulkan guarantees).
shared vec2 oddLevel[2048];
shared vec2 evenLevel[1024];

vec2 node(uint level, uint n) { return (level % 2u) == 1u ? oddLevel[n] : evenLevel[n]; }

void main() {
    uint row = gl_WorkGroupID.x;
    uint columns = uint(mm.grid.y);
    uint levels = uint(mm.tree.x);
    uint thread = gl_LocalInvocationID.x;
    uint width = columns;  // of the level below
    float size = 1.0;
    float inverseSize = 1.0;
    for (uint level = 1u; level < levels; ++level) {
        uint below = level - 1u;
        uint nodes = (width + 1u) / 2u;
        size *= 2.0;
        inverseSize *= 0.5;
        ivec2 origin = ivec2(levelOrigin(size, inverseSize)) + ivec2(0, int(row));
        for (uint n = thread; n < nodes; n += kThreads) {
            vec2 left;
            vec2 right;
            if (level == 1u) {
                left = imageLoad(treeImage, ivec2(2u * n, row)).rg;
                right = 2u * n + 1u < width ? imageLoad(treeImage, ivec2(2u * n + 1u, row)).rg
                                            : left;
            } else {
                left = node(below, 2u * n);
                right = 2u * n + 1u < width ? node(below, 2u * n + 1u) : left;
            }
            vec2 merged = mergeNodes(left, right);
            if ((level % 2u) == 1u) {
                oddLevel[n] = merged;
            } else {
                evenLevel[n] = merged;
            }
            imageStore(treeImage, origin + ivec2(n, 0), vec4(merged, 0.0, 0.0));
        }
        barrier();  // level k is complete (shared memory) before level k+1 reads it
        width = nodes;
    }
}
