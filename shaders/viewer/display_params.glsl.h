// The push constants of the viewer's display pass, defined once for GLSL (display.frag: the
// block `DisplayParams`, instance `params`) and C++ (tools/viewer/display_pass.cpp); a field
// list (common/fields.glsl).
#define VS_DISPLAY_PARAMS(FIELD, ARRAY)                                                        \
    FIELD(vec2, size)                                                                          \
    FIELD(float, exposure)                                                                     \
    FIELD(float, aov)    /* tools/viewer DisplayAov: 0 final, 1 scatter, 2 transmittance, 3 status */ \
    FIELD(float, encode) /* 1: display codes, 0: linear */
