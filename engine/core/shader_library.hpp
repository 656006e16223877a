#pragma once
// SPIR-V compiled from shaders/ at build time and linked into the binary (cmake/Shaders.cmake).

#include <cstdint>
#include <span>
#include <string_view>

namespace vs {

enum class ShaderStage { Vertex, Fragment, Compute };

struct ShaderBinary {
    std::string_view name;  ///< path under shaders/ without ".glsl", e.g. "blur/blur.frag"
    ShaderStage stage;
    std::span<const uint32_t> code;
};

/// Every shader of the engine, in build order.
std::span<const ShaderBinary> engineShaders();

/// The engine shader called `name`; throws vs::Error naming it when there is none.
const ShaderBinary& engineShader(std::string_view name);

}  // namespace vs
