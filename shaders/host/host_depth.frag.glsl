#version 450
#extension GL_GOOGLE_include_directive : require
// The host's depth input (hardware depth in either convention, an eye-distance or a
// view-depth image) as volshadow's surface distance: the eye-to-surface distance along the
// pixel's ray, 0 where the pixel sees no surface.
#include "common/frame.glsl"
#include "host/host_params.glsl"

layout(set = 0, binding = 1) uniform sampler2D hostDepth;
layout(push_constant) uniform HostDepth {
    VS_HOST_DEPTH_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} host;

layout(location = 0) out float surfaceDistance;

void main() {
    vec2 uv = gl_FragCoord.xy * frame.imageSize.zw;
    if (host.mode.z > 0.5) {
        uv.y = 1.0 - uv.y;
    }
    float value = textureLod(hostDepth, uv, 0.0).r;
    // > 0 for every pixel of a view narrower than 180 degrees.
    float along = dot(cameraRay(gl_FragCoord.xy), frame.cameraForward.xyz);
    int kind = int(host.mode.x + 0.5);
    float distance = 0.0;
    if (kind == kHostDepthHardware) {
        if (value != host.mode.y) {
            float z = (host.unproject.x - value * host.unproject.y) /
                      (value * host.unproject.z - host.unproject.w);
            distance = -z / along;
        }
    } else if (kind == kHostDepthEyeDistance) {
        distance = value;
    } else {
        distance = value / along;
    }
    // Surfaces past the medium's far limit end their ray there; NaN and <= 0 mean no surface.
    float far = frame.cameraPosition.w / along;
    surfaceDistance = distance > 0.0 ? min(distance, far) : 0.0;
}
