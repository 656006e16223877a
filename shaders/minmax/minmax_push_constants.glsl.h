// The push constants of the min-max method's fragment-form log passes, defined once for GLSL
// (the blocks below, in minmax_level.frag, minmax_merge.frag, prefix_step.frag,
// prefix_block_sums.frag and prefix_within_blocks.frag) and C++
// (engine/passes/minmax/minmax_push_constants.hpp); field lists (common/fields.glsl).

// `minmax level k`: the block `Level`, instance `level`.
#define VS_MINMAX_LEVEL_PARAMS(FIELD, ARRAY)                             \
    FIELD(vec4, source) /* xy: origin of level k-1, z: its width */      \
    FIELD(vec4, target) /* xy: origin of level k, zw: atlas width and height */

// `minmax merge`: the block `Atlas`, instance `atlas`.
#define VS_MINMAX_MERGE_PARAMS(FIELD, ARRAY) FIELD(vec4, size) /* atlas width, height */

// `prefix step s`: the block `Step`, instance `step`.
#define VS_PREFIX_STEP_PARAMS(FIELD, ARRAY) \
    FIELD(vec4, size) /* width, height, k = radix^s (the reach), r = the radix */

// `prefix block sums` and `prefix within blocks`: the block `Blocks`, instance `blocks`. Their
// loops run at most VS_PREFIX_MAX_BLOCK times; the C++ block size is checked against it.
#define VS_PREFIX_MAX_BLOCK 16
#define VS_PREFIX_BLOCK_PARAMS(FIELD, ARRAY) \
    FIELD(vec4, size) /* terms' width, height, B = texels a block, the block table's width */
