#pragma once
// The C++ side of shaders/host/host_params.glsl (std140, vec4s and mat4s only).

#include <glm/glm.hpp>

namespace vs::passes {

struct HostDepthParams {
    glm::vec4 unproject;  ///< P[3][2], P[3][3], P[2][3], P[2][2] of the host's projection
    glm::vec4 mode;       ///< kind (HostDepthKind), the no-surface depth, flip rows, unused
};
static_assert(sizeof(HostDepthParams) == 2 * 16, "must match shaders/host/host_params.glsl");

/// HostDepthParams::mode.x (the kHostDepth* constants of host_params.glsl).
enum class HostDepthKind { Hardware = 0, EyeDistance = 1, ViewDepth = 2 };

struct HostShadowParams {
    glm::mat4 viewProjection[6];
    glm::mat4 inverseViewProjection[6];
    glm::vec4 params;  ///< layers, the no-occluder depth, orthographic, distance texels
};
static_assert(sizeof(HostShadowParams) == 12 * 64 + 16, "must match shaders/host/host_params.glsl");

struct HostFaceParams {
    glm::vec4 s, t, m;  ///< a cube face's axes (scene::kCubeFaces)
    glm::vec4 layer;    ///< the host layer this draw samples, unused
};
static_assert(sizeof(HostFaceParams) == 4 * 16, "must match shaders/host/host_params.glsl");

/// What the scatter output's alpha holds (HostOutputParams::mode.z).
enum class ScatterAlpha {
    One = 0,
    Status = 1,   ///< the min-max scatter pass's: 1 traversed, 2 bound hit, 0 ray-marched
    Marched = 2,  ///< 0: every pixel ray-marched (Method::Raymarch)
};

struct HostOutputParams {
    glm::vec4 mode;  ///< flip rows, transmittance draw, ScatterAlpha, unused
};
static_assert(sizeof(HostOutputParams) == 16, "must match shaders/host/host_params.glsl");

}  // namespace vs::passes
