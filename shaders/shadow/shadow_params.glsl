layout(push_constant) uniform ShadowParams {
    mat4 viewProjection;
    vec4 origin;   // xyz: light position or directional start plane; w unused
    vec4 forward;  // xyz: direction light travels; w = 1 for a directional map
} shadow;
