#pragma once
// The C++ side of shaders/host/host_params.glsl: the fields are defined once, for GLSL and
// C++, in shaders/host/host_params.glsl.h (offsets checked against std140).

#include "vk/std140_fields.hpp"

#include "../../../shaders/host/host_params.glsl.h"

namespace vs::passes {

struct HostDepthParams {
    VS_STD140_FIELDS(VS_HOST_DEPTH_PARAMS)
};

/// HostDepthParams::mode.x (the kHostDepth* constants of host_params.glsl).
enum class HostDepthKind { Hardware = 0, EyeDistance = 1, ViewDepth = 2 };

struct HostShadowParams {
    VS_STD140_FIELDS(VS_HOST_SHADOW_PARAMS)
};

struct HostFaceParams {
    VS_STD140_FIELDS(VS_HOST_FACE_PARAMS)
};

/// What the scatter output's alpha holds (HostOutputParams::mode.z).
enum class ScatterAlpha {
    One = 0,
    Status = 1,   ///< the min-max scatter pass's: 1 traversed, 2 bound hit, 0 ray-marched
    Marched = 2,  ///< 0: every pixel ray-marched (Method::Raymarch)
};

struct HostOutputParams {
    VS_STD140_FIELDS(VS_HOST_OUTPUT_PARAMS)
};

}  // namespace vs::passes
