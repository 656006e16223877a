// The per-frame constants of every pass (the "constant registers"): camera, light, shadow map
// and medium. Defined once for GLSL (common/frame.glsl: the block `Frame`, instance `frame`)
// and C++ (engine/passes/frame_uniforms.hpp: struct FrameUniforms, filled by
// makeFrameUniforms); a field list (common/fields.glsl), std140, vec4s and a mat4.
#define VS_FRAME_UNIFORMS(FIELD, ARRAY)                                                      \
    FIELD(mat4, cameraViewProjection)                                                        \
    FIELD(vec4, cameraPosition) /* xyz; w = zfar */                                          \
    FIELD(vec4, cameraForward)  /* xyz; w = tan(yfov / 2) */                                 \
    FIELD(vec4, cameraRight)    /* xyz; w = aspect (width / height) */                       \
    FIELD(vec4, cameraUp)       /* xyz; w = znear */                                         \
    FIELD(vec4, imageSize)      /* width, height, 1/width, 1/height */                       \
    FIELD(vec4, lightPosition)  /* xyz; w = light type (0 point, 1 spot, 2 directional) */   \
    FIELD(vec4, lightForward)   /* xyz: direction light travels; w = cos(outer cone) */      \
    FIELD(vec4, lightRight)     /* xyz; w = cos(inner cone) */                               \
    FIELD(vec4, lightUp)        /* xyz; w = tan(half angle) of the spot map */               \
    FIELD(vec4, lightIntensity) /* rgb: I0 or E; w = 1 with a projector texture */           \
    /* x = map size, y = depth range, z = directional radius, w = relative bias */           \
    FIELD(vec4, shadowParams)                                                                \
    /* xyz: map origin (light or directional start plane); w = absolute bias */              \
    FIELD(vec4, shadowOrigin)                                                                \
    FIELD(vec4, sigmaS) /* rgb; w = g */                                                     \
    FIELD(vec4, sigmaT) /* rgb; w = ray-march steps */
