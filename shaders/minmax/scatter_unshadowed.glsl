// The min-max method's one pass when nothing casts a shadow into the visible volume
// (docs/architecture.md, "Simulate only what the scene calls for"): every camera ray is lit
// over its whole length, so its in-scattering is one lit run, [0, x_end], summed from the
// tables (in closed form for a directional light) as the walk of scatter.glsl sums each of
// its runs: no shadow map, no rectified map, no tree, no walk. The pixels near the epipole,
// where the tables do not hold, are marched here as well, so this is the frame's only
// scattering pass. Output alpha: 1, or 0 for a marched pixel (as the walk and the epipole
// pass leave it).
#extension GL_EXT_control_flow_attributes : require
#define SHADOW_NONE 1
#include "raymarch/raymarch.glsl"
#include "minmax/minmax.glsl"
#include "minmax/lit_runs.glsl"


vec4 unshadowedScatter(vec2 pixel) {
    vec3 v = cameraRay(pixel);
    if (marchedPixel(v)) {
        return vec4(marchEpipolePixel(pixel), 0.0);
    }
    float cosBeta;
    float xEnd =
        beginRay(v, textureLod(surfaceDistanceMap, pixel * frame.imageSize.zw, 0.0).r, cosBeta);
    loadKernel();
    clearSums();
    addEdge(0.0, -1.0);  // the run opens at the eye
    closeAtEnd(xEnd);    // and closes at the ray's end
    return vec4(scatteredRadiance(cosBeta), 1.0);
}

// The fragment form writes a colour attachment, the compute form (COMPUTE_FORM) a storage
// image from 8x8 groups; both run unshadowedScatter per pixel.
#define PIXEL_VALUE unshadowedScatter
#include "common/pixel_main.glsl"
