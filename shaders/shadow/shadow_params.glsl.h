// The push constants of the shadow-map passes, defined once for GLSL (shadow/shadow_params.glsl:
// the block `ShadowParams`, instance `shadow`) and C++ (engine/passes/shadow_map/shadow_params.hpp);
// a field list (common/fields.glsl).
#define VS_SHADOW_PARAMS(FIELD, ARRAY)                                                  \
    FIELD(mat4, viewProjection)                                                         \
    FIELD(vec4, origin)  /* xyz: light position or directional start plane; w unused */ \
    FIELD(vec4, forward) /* xyz: direction light travels; w = 1 for a directional map */
