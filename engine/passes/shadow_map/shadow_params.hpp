#pragma once
// The shadow-map passes' push constants, as C++: the fields are defined once, for both
// languages, in shaders/shadow/shadow_params.glsl.h (the light's view-projection, origin and
// direction; no descriptors).

#include "vk/std140_fields.hpp"

#include "../../../shaders/shadow/shadow_params.glsl.h"

namespace vs::passes {

struct ShadowParams {
    VS_STD140_FIELDS(VS_SHADOW_PARAMS)
};

}  // namespace vs::passes
