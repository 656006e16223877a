#version 450
#extension GL_GOOGLE_include_directive : require
// The host's shadow map resampled into volshadow's layout (engine/scene/light_projection.hpp):
// each texel's central light ray is projected into the host's layers, the host's depth there
// unprojected onto that ray, and its distance stored. Where the layouts agree texel for texel
// (engine/api derives volshadow's spot and directional layout from the host's matrices) this
// is an exact copy. A point light's six layers: each draw samples one
// of them and writes the texels whose ray meets that layer first; the others keep the clear
// value (no occluder).
#include "common/frame.glsl"
#include "host/host_params.glsl"

layout(set = 0, binding = 1) uniform sampler2D hostShadow;
layout(set = 0, binding = 6, std140) uniform HostShadow {
    VS_HOST_SHADOW_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} hs;
layout(push_constant) uniform HostFace {
    VS_HOST_FACE_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} face;

layout(location = 0) out float storedDistance;

const float kNoOccluder = 1.0e30;  // scene::kNoOccluder

void main() {
    vec2 uv = gl_FragCoord.xy / frame.shadowParams.x;
    vec2 st = 2.0 * uv - 1.0;
    bool directional = frame.lightPosition.w == kLightDirectional;
    vec3 origin = frame.shadowOrigin.xyz;
    vec3 onRay;
    if (directional) {
        float radius = frame.shadowParams.z;
        onRay = origin + radius * (frame.lightForward.xyz + st.x * frame.lightRight.xyz -
                                   st.y * frame.lightUp.xyz);
    } else if (frame.lightPosition.w == kLightSpot) {
        float tanHalf = frame.lightUp.w;
        onRay = origin + normalize(frame.lightForward.xyz + tanHalf * (st.x * frame.lightRight.xyz -
                                                                       st.y * frame.lightUp.xyz));
    } else {
        onRay = origin + normalize(face.m.xyz + st.x * face.s.xyz + st.y * face.t.xyz);
    }

    float stored = kNoOccluder;
    int layers = int(hs.params.x + 0.5);
    int sampled = int(face.layer.x + 0.5);
    for (int k = 0; k < 6; ++k) {
        if (k >= layers) {
            break;
        }
        vec4 clip = hs.viewProjection[k] * vec4(onRay, 1.0);
        if (clip.w <= 0.0) {
            continue;
        }
        vec3 ndc = clip.xyz / clip.w;
        if (abs(ndc.x) > 1.0 || abs(ndc.y) > 1.0) {
            continue;
        }
        if (k != sampled) {
            discard;  // another layer's draw writes this texel
        }
        float depth = textureLod(hostShadow, 0.5 * ndc.xy + 0.5, 0.0).r;
        if (hs.params.w > 0.5) {
            // Distances already, measured from the light (the directional map's clip-depth-0
            // plane, which is volshadow's start plane: engine/api/host_light.cpp).
            stored = depth >= 0.5 * kNoOccluder ? kNoOccluder : depth;
        } else if (depth != hs.params.y) {
            vec4 q = hs.inverseViewProjection[k] * vec4(ndc.xy, depth, 1.0);
            vec3 occluder = q.xyz / q.w;
            stored = directional ? dot(occluder - origin, frame.lightForward.xyz)
                                 : length(occluder - origin);
        }
        storedDistance = stored;
        return;
    }
    discard;  // no host layer sees this ray: the clear value (no occluder) stays
}
