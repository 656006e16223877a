// Brute-force ray marching of equation (1): N equal steps from the eye to the surface (or
// the far plane), one shadow-map lookup at the midpoint of each step. Shared by the fragment
// and the compute form so both compute the same value.
#include "common/frame.glsl"
#include "common/lighting.glsl"

layout(set = 0, binding = 3) uniform sampler2D surfaceDistanceMap;

// A DX9-class loop needs a fixed bound; the step count is a uniform below it.
const int kMaxMarchSteps = 16384;

// The integrand of equation (1) at distance s along `direction` (without ds).
vec3 inScattering(vec3 direction, float s) {
    vec3 p = frame.cameraPosition.xyz + s * direction;
    if (shadowVisibility(p) <= 0.0) {
        return vec3(0.0);
    }
    vec3 travel;
    float lightDistance;
    vec3 incident = incidentRadiance(p, travel, lightDistance);
    float phase = henyeyGreenstein(dot(travel, -direction), frame.sigmaS.w);
    return exp(-frame.sigmaT.rgb * (s + lightDistance)) * incident * phase;
}

// For rays that pass close to a point or spot light (the pixels near the epipole): equal
// steps in phi = atan((s - s*) / h), s* the closest approach and h its distance, instead of
// equal steps in s. Since ds / r^2 = dphi / h, the 1/r^2 peak becomes smooth in phi and N
// steps resolve it (docs/numerics.md).
vec3 marchRayNearLight(vec2 pixelCentre) {
    float surfaceDistance =
        textureLod(surfaceDistanceMap, pixelCentre * frame.imageSize.zw, 0.0).r;
    vec3 direction = cameraRay(pixelCentre);
    float len = rayLength(direction, surfaceDistance);
    vec3 toLight = frame.lightPosition.xyz - frame.cameraPosition.xyz;
    float closest = dot(toLight, direction);
    float h = max(length(toLight - closest * direction), 1e-6 * max(len, 1e-6));
    float phi0 = atan(-closest / h);
    float phi1 = atan((len - closest) / h);
    int steps = int(frame.sigmaT.w);
    float dphi = (phi1 - phi0) / float(steps);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < kMaxMarchSteps; ++i) {
        if (i >= steps) {
            break;
        }
        float phi = phi0 + (float(i) + 0.5) * dphi;
        float c = cos(phi);
        float s = closest + h * tan(phi);
        sum += inScattering(direction, s) * (h / (c * c));
    }
    return frame.sigmaS.rgb * sum * dphi;
}

// A ray that comes closer to a point or spot light than this many steps is marched in phi
// (marchRayNearLight). The 1/r^2 peak is a Lorentzian of width r_min, and the midpoint rule
// misses it by about 2 exp(-2 pi r_min / ds) relative: 4e-3 at one step, 7e-6 at two, so the
// switch changes no pixel visibly, and a ray starting next to the light (r_min -> 0) is no
// longer a few samples on the flank of its peak (docs/numerics.md).
const float kNearLightSteps = 2.0;

vec3 marchRay(vec2 pixelCentre) {
    float surfaceDistance =
        textureLod(surfaceDistanceMap, pixelCentre * frame.imageSize.zw, 0.0).r;
    vec3 direction = cameraRay(pixelCentre);
    float len = rayLength(direction, surfaceDistance);
    int steps = int(frame.sigmaT.w);
    float ds = len / float(steps);
    if (frame.lightPosition.w != kLightDirectional) {
        vec3 toLight = frame.lightPosition.xyz - frame.cameraPosition.xyz;
        float closest = clamp(dot(toLight, direction), 0.0, len);
        if (length(toLight - closest * direction) < kNearLightSteps * ds) {
            return marchRayNearLight(pixelCentre);
        }
    }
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

// A pixel near the epipole, which the min-max passes leave to a march (algorithm.md 9): a
// directional light has no 1/r^2 peak to resolve. A cube map is a point light's: its variant
// runs the one march, since on lavapipe a SIMD batch runs the code of both sides of a branch
// (the compute form's epipole pass at 1024x1024 with 64 steps: 63 ms with both, 30 with one).
vec3 marchEpipolePixel(vec2 pixelCentre) {
#if defined(SHADOW_CUBE)
    return marchRayNearLight(pixelCentre);
#else
    return frame.lightPosition.w == kLightDirectional ? marchRay(pixelCentre)
                                                      : marchRayNearLight(pixelCentre);
#endif
}
