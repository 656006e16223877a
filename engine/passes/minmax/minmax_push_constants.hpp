#pragma once
// The C++ side of the min-max log passes' push constants: their fields are defined once, for
// GLSL and C++, in shaders/minmax/minmax_push_constants.glsl.h (offsets checked against
// std140).

#include "vk/std140_fields.hpp"

#include "../../../shaders/minmax/minmax_push_constants.glsl.h"

namespace vs::passes {

struct MinmaxLevelParams {
    VS_STD140_FIELDS(VS_MINMAX_LEVEL_PARAMS)
};

struct MinmaxMergeParams {
    VS_STD140_FIELDS(VS_MINMAX_MERGE_PARAMS)
};

struct PrefixStepParams {
    VS_STD140_FIELDS(VS_PREFIX_STEP_PARAMS)
};

struct PrefixBlockParams {
    VS_STD140_FIELDS(VS_PREFIX_BLOCK_PARAMS)
};

}  // namespace vs::passes
