// Per-frame constants (the "constant registers"): camera, light, shadow map and medium. The
// fields are defined once for GLSL and C++ in common/frame_uniforms.glsl.h.
#include "common/fields.glsl"
#include "common/frame_uniforms.glsl.h"
layout(set = 0, binding = 0, std140) uniform Frame {
    VS_FRAME_UNIFORMS(VS_FIELD, VS_FIELD_ARRAY)
} frame;

const float kPi = 3.14159265358979;
const float kLightPoint = 0.0;
const float kLightSpot = 1.0;
const float kLightDirectional = 2.0;

// The unit camera ray through a pixel centre (same formula as engine/reference).
vec3 cameraRay(vec2 pixelCentre) {
    vec2 ndc = vec2(pixelCentre.x * frame.imageSize.z * 2.0 - 1.0,
                    1.0 - pixelCentre.y * frame.imageSize.w * 2.0);
    float tanHalf = frame.cameraForward.w;
    return normalize(frame.cameraForward.xyz + ndc.x * tanHalf * frame.cameraRight.w *
                     frame.cameraRight.xyz + ndc.y * tanHalf * frame.cameraUp.xyz);
}

// Where a camera ray stops: the surface distance from the camera pass, or the far plane.
float rayLength(vec3 direction, float surfaceDistance) {
    if (surfaceDistance > 0.0) {
        return surfaceDistance;
    }
    return frame.cameraPosition.w / max(dot(direction, frame.cameraForward.xyz), 1e-6);
}
