// What the host output and host composite passes read (engine/passes/host_io): the frame, the
// surface distances, the in-scattering unless NO_SCATTER (sigma_s = 0: no scattering pass
// ran), and their push constants; hostPixel() is volshadow's pixel for this fragment.
#include "common/frame.glsl"
#include "host/host_params.glsl"

layout(set = 0, binding = 3) uniform sampler2D surfaceDistanceMap;
#if !defined(NO_SCATTER)
layout(set = 0, binding = 4) uniform sampler2D scatterRadiance;
#endif
layout(push_constant) uniform HostOutput {
    VS_HOST_OUTPUT_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} host;

// The host's pixel (x, y) is volshadow's (x, H - 1 - y) when its rows run bottom to top.
vec2 hostPixel() {
    vec2 pixel = gl_FragCoord.xy;
    if (host.mode.x > 0.5) {
        pixel.y = frame.imageSize.y - pixel.y;
    }
    return pixel;
}
