// A node of the min-max tree (algorithm.md 6) from its two children: the min of the mins and
// the max of the maxes. A texel of the tree atlas holds the two children of a node,
// (minLeft, maxLeft, minRight, maxRight) (engine/passes/minmax/tree_atlas.hpp): the node is
// the merge of its halves, nodeOf. Shared by both forms of the tree build (minmax_level.frag,
// minmax_tree.comp).
vec2 mergeNodes(vec2 left, vec2 right) {
    return vec2(min(left.x, right.x), max(left.y, right.y));
}

vec2 nodeOf(vec4 children) { return mergeNodes(children.xy, children.zw); }
