// Per-frame constants (the "constant registers"): camera, light, shadow map and medium.
// Mirrored field for field by engine/passes/frame_uniforms.hpp (std140, vec4s only).
layout(set = 0, binding = 0, std140) uniform Frame {
    mat4 cameraViewProjection;
    vec4 cameraPosition;  // xyz; w = zfar
    vec4 cameraForward;   // xyz; w = tan(yfov / 2)
    vec4 cameraRight;     // xyz; w = aspect (width / height)
    vec4 cameraUp;        // xyz; w = znear
    vec4 imageSize;       // width, height, 1/width, 1/height
    vec4 lightPosition;   // xyz; w = light type (0 point, 1 spot, 2 directional)
    vec4 lightForward;    // xyz: direction light travels; w = cos(outer cone)
    vec4 lightRight;      // xyz; w = cos(inner cone)
    vec4 lightUp;         // xyz; w = tan(half angle) of the spot map
    vec4 lightIntensity;  // rgb: I0 or E; w = 1 with a projector texture
    vec4 shadowParams;    // x = map size, y = depth range, z = directional radius, w = relative bias
    vec4 shadowOrigin;    // xyz: map origin (light or directional start plane); w = absolute bias
    vec4 sigmaS;          // rgb; w = g
    vec4 sigmaT;          // rgb; w = ray-march steps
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
