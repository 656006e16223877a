// Constants of the passes that turn a host's inputs into volshadow's and write its outputs
// (engine/passes/host_io), defined once for GLSL (the blocks HostDepth, HostShadow, HostFace
// and HostOutput of host_depth.frag, host_shadow.frag and host_output_inputs.glsl) and C++
// (engine/passes/host_io/host_params.hpp: the structs named below); field lists
// (common/fields.glsl), std140, vec4s and mat4s.

// Push constants of `host depth` (HostDepthParams). unproject: hardware depth d to view-space
// z: z = (x - d y) / (d z - w), with x = P[3][2], y = P[3][3], z = P[2][3], w = P[2][2] of
// the host's projection P (column-major). mode: x: the input's kind (0 hardware depth, 1 eye
// distance, 2 view depth: HostDepthKind); y: the depth a pixel without a surface holds (1
// standard, 0 reversed); z: 1 when the host's rows run bottom to top (a GL-style
// projection); w unused.
#define VS_HOST_DEPTH_PARAMS(FIELD, ARRAY) FIELD(vec4, unproject) FIELD(vec4, mode)

// Uniforms of `host shadow` (HostShadowParams): the host's shadow-map layers as rendered.
// params: x: host layers (1 or 6); y: the depth an empty texel holds (1 standard, 0
// reversed); z: 1 when the map is orthographic (a directional light); w: 1 when the texels
// hold distances from the light (ShadowMapKind::Distance), 0 depth.
#define VS_HOST_SHADOW_PARAMS(FIELD, ARRAY)                                   \
    ARRAY(mat4, viewProjection, 6)        /* world -> clip of each host layer */ \
    ARRAY(mat4, inverseViewProjection, 6) /* clip -> world */                 \
    FIELD(vec4, params)

// Push constants of `host shadow` (HostFaceParams), one pass per face volshadow's map has, one
// draw per host layer: for a cube face, its axes s, t, m (scene::kCubeFaces: a texel at face
// coordinates (u, v) looks along m + (2u - 1) s + (2v - 1) t), unused for a 2D map; layer.x:
// the host layer the draw samples (a 2D view of it: texture arrays are Direct3D 10).
#define VS_HOST_FACE_PARAMS(FIELD, ARRAY) \
    FIELD(vec4, s) FIELD(vec4, t) FIELD(vec4, m) FIELD(vec4, layer)

// Push constants of the output passes (HostOutputParams). mode: x: 1 when the host's rows run
// bottom to top (a GL-style projection); y: 1 for the composite's transmittance draw, 0 for
// its in-scattering draw; z: what the scatter output's alpha holds (passes::ScatterAlpha); w
// unused.
#define VS_HOST_OUTPUT_PARAMS(FIELD, ARRAY) FIELD(vec4, mode)
