#include "common/fields.glsl"
#include "demo/demo_params.glsl.h"
layout(push_constant) uniform DemoParams {
    VS_DEMO_PARAMS(VS_FIELD, VS_FIELD_ARRAY)
} params;
