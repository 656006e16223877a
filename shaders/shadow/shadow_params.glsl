#include "common/fields.glsl"
#include "shadow/shadow_params.glsl.h"
layout(push_constant) uniform ShadowParams {
    VS_SHADOW_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} shadow;
