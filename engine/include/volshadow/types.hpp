#pragma once
// Plain value types of the public API. Matrices and vectors are float arrays, so that a host
// needs no particular math library: a glm::mat4 or a float[16] in column-major order copies
// straight in.

#include <array>
#include <cstdint>

namespace volshadow {

using Vec3 = std::array<float, 3>;
/// Column-major 4x4 matrix: element (row r, column c) is m[c * 4 + r] (GLM's and GLSL's order).
using Mat4 = std::array<float, 16>;

/// How a pass runs: fragment passes obey the DX9-class profile (docs/dx9-profile.md); the
/// compute form exists for comparison; a transfer pass only copies (uploads of tables from a
/// staging buffer, what a DX9 part does with UpdateTexture).
enum class PassForm { Fragment, Compute, Transfer };

/// The in-scattering method: brute-force ray marching, or the 1D min-max mipmap method of
/// Chen, Baran, Durand and Jarosz (I3D 2011).
enum class Method { Raymarch, Minmax };

enum class LightType { Point, Spot, Directional };

/// Which end of [0, 1] a depth buffer holds the near plane at.
enum class DepthConvention {
    Standard,  ///< near at 0, far at 1 (cleared to 1)
    Reversed,  ///< near at 1, far at 0 (cleared to 0)
};

const char* toString(PassForm form);
const char* toString(Method method);
const char* toString(LightType type);

}  // namespace volshadow
