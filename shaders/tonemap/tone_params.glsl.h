// The push constants of `tonemap`, defined once for GLSL (tonemap.frag: the block
// `ToneParams`, instance `params`) and C++ (engine/passes/tonemap/tonemap_pass.cpp); a field
// list (common/fields.glsl).
#define VS_TONE_PARAMS(FIELD, ARRAY)                \
    FIELD(vec2, size) /* the image, in pixels */    \
    FIELD(float, exposure)
