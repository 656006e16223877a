// Brute-force ray marching of equation (1): N equal steps from the eye to the surface (or
// the far plane), one shadow-map lookup at the midpoint of each step. Shared by the fragment
// and the compute form so both compute the same value.
#include "common/frame.glsl"
#include "common/lighting.glsl"

layout(set = 0, binding = 3) uniform sampler2D surfaceDistanceMap;

// A DX9-class loop needs a fixed bound; the step count is a uniform below it.
const int kMaxMarchSteps = 16384;

vec3 marchRay(vec2 pixelCentre) {
    float surfaceDistance =
        textureLod(surfaceDistanceMap, pixelCentre * frame.imageSize.zw, 0.0).r;
    vec3 direction = cameraRay(pixelCentre);
    float len = rayLength(direction, surfaceDistance);
    int steps = int(frame.sigmaT.w);
    float ds = len / float(steps);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < kMaxMarchSteps; ++i) {
        if (i >= steps) {
            break;
        }
        float s = (float(i) + 0.5) * ds;
        vec3 p = frame.cameraPosition.xyz + s * direction;
        float visible = shadowVisibility(p);
        if (visible > 0.0) {
            vec3 travel;
            float lightDistance;
            vec3 incident = incidentRadiance(p, travel, lightDistance);
            float phase = henyeyGreenstein(dot(travel, -direction), frame.sigmaS.w);
            sum += exp(-frame.sigmaT.rgb * (s + lightDistance)) * incident * phase;
        }
    }
    return frame.sigmaS.rgb * sum * ds;
}
