// The host's two output images: in-scattered radiance and transmittance exp(-sigma_t d), in
// the host's row order and formats. NO_SCATTER: a medium that only absorbs (sigma_s = 0): no
// scattering pass ran, the scatter image is black.
#include "host/host_output_inputs.glsl"

layout(location = 0) out vec4 scatterOut;
layout(location = 1) out vec4 transmittanceOut;

void main() {
    vec2 pixel = hostPixel();
    vec2 uv = pixel * frame.imageSize.zw;
    float len = rayLength(cameraRay(pixel), textureLod(surfaceDistanceMap, uv, 0.0).r);
#if defined(NO_SCATTER)
    vec4 scatter = vec4(0.0, 0.0, 0.0, 1.0);  // alpha as a traversed min-max pixel's
#else
    vec4 scatter = textureLod(scatterRadiance, uv, 0.0);
#endif
    // mode.z: what alpha carries (passes::ScatterAlpha): 1; the min-max status the scatter
    // pass wrote; 0, every pixel ray-marched.
    float alpha = host.mode.z < 0.5 ? 1.0 : (host.mode.z < 1.5 ? scatter.a : 0.0);
    scatterOut = vec4(scatter.rgb, alpha);
    transmittanceOut = vec4(exp(-frame.sigmaT.rgb * len), 1.0);
}
