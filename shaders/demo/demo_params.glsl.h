// The push constants of the demo passes, defined once for GLSL (demo/params.glsl: the block
// `DemoParams`, instance `params`) and C++ (engine/passes/demo/demo_passes.cpp); a field list
// (common/fields.glsl).
#define VS_DEMO_PARAMS(FIELD, ARRAY)                        \
    FIELD(vec2, size)       /* target size in texels */     \
    FIELD(vec2, axis)       /* blur: (1,0) or (0,1) */      \
    FIELD(float, frequency) /* pattern */                   \
    FIELD(float, sigma)     /* blur */
