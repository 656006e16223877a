// Camera pass: diffuse surface radiance (with the shadow-map lookup and the light's
// extinction on its way to the surface) and the distance from the eye to the surface.
#include "common/frame.glsl"
#include "common/lighting.glsl"

layout(set = 0, binding = 3) uniform sampler2D baseColorTexture;
#include "common/fields.glsl"
#include "camera/material_params.glsl.h"
layout(push_constant) uniform MaterialParams {
    VS_MATERIAL_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} material;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 texcoord;
layout(location = 0) out vec4 surfaceRadiance;
layout(location = 1) out float surfaceDistance;

void main() {
    vec3 toEye = frame.cameraPosition.xyz - worldPosition;
    surfaceDistance = length(toEye);
    vec3 n = normalize(worldNormal);
    // Surfaces are two-sided: shade the side the camera sees.
    if (dot(n, toEye) < 0.0) {
        n = -n;
    }
    vec3 albedo = material.baseColor.rgb * textureLod(baseColorTexture, texcoord, 0.0).rgb;
    vec3 travel;
    float lightDistance;
    vec3 incident = incidentRadiance(worldPosition, travel, lightDistance);
    float cosine = max(dot(n, -travel), 0.0);
    // Offset along the normal so the surface does not shadow itself at the map's resolution.
    vec3 lookup = worldPosition + n * (2e-3 * frame.shadowParams.y);
    float visible = cosine > 0.0 ? shadowVisibility(lookup) : 0.0;
    vec3 extinction = exp(-frame.sigmaT.rgb * lightDistance);
    surfaceRadiance = vec4(albedo / kPi * incident * extinction * cosine * visible, 1.0);
}
