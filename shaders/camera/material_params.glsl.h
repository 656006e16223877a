// The camera pass's push constants, defined once for GLSL (camera/surface.glsl: the block
// `MaterialParams`, instance `material`) and C++ (engine/passes/camera/camera_pass.cpp); a field
// list (common/fields.glsl).
#define VS_MATERIAL_PARAMS(FIELD, ARRAY) FIELD(vec4, baseColor) /* linear RGBA factor */
