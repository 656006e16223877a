// Constants of the passes that turn a host's inputs into volshadow's and write its outputs
// (engine/passes/host_io). Mirrored by engine/passes/host_io/host_params.hpp (std140, vec4s
// and mat4s only, so the C++ layout is the GLSL layout).

// Push constants of `host depth`.
struct HostDepthParams {
    // Hardware depth d to view-space z: z = (x - d y) / (d z - w), with x = P[3][2],
    // y = P[3][3], z = P[2][3], w = P[2][2] of the host's projection P (column-major).
    vec4 unproject;
    // x: the input's kind (0 hardware depth, 1 eye distance, 2 view depth); y: the depth a
    // pixel without a surface holds (1 standard, 0 reversed); z: 1 when the host's rows run
    // bottom to top (a GL-style projection); w unused.
    vec4 mode;
};

// Uniforms of `host shadow`: the host's shadow-map layers as rendered.
struct HostShadowParams {
    mat4 viewProjection[6];         // world -> clip of each host layer
    mat4 inverseViewProjection[6];  // clip -> world
    // x: host layers (1 or 6); y: the depth an empty texel holds (1 standard, 0 reversed);
    // z: 1 when the map is orthographic (a directional light); w: 1 when the texels hold
    // distances from the light (ShadowMapKind::Distance), 0 depth.
    vec4 params;
};

// Push constants of `host shadow`, one pass per face volshadow's map has, one draw per host
// layer: for a cube face, its axes (scene::kCubeFaces: a texel at face coordinates (u, v)
// looks along m + (2u - 1) s + (2v - 1) t), unused for a 2D map; layer.x: the host layer the
// draw samples (a 2D view of it: texture arrays are Direct3D 10).
struct HostFaceParams {
    vec4 s;
    vec4 t;
    vec4 m;
    vec4 layer;
};

// Push constants of the output passes.
struct HostOutputParams {
    // x: 1 when the host's rows run bottom to top (a GL-style projection); y: 1 for the
    // composite's transmittance draw, 0 for its in-scattering draw; z: what the scatter
    // output's alpha holds (passes::ScatterAlpha); w unused.
    vec4 mode;
};

const int kHostDepthHardware = 0;
const int kHostDepthEyeDistance = 1;
const int kHostDepthViewDepth = 2;
