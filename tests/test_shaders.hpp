#pragma once
// Shaders compiled from tests/shaders/ for the tests only (see tests/CMakeLists.txt).

#include <span>

#include "core/shader_library.hpp"

namespace vs {

/// Every shader under tests/shaders/, named by its path there without ".glsl".
std::span<const ShaderBinary> testShaders();

}  // namespace vs
