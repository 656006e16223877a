#pragma once
// What a pipeline needs to know about its shaders, read from their SPIR-V (with SPIRV-Tools,
// through engine/dx9's module parser) instead of typed again in C++: each descriptor the entry
// point uses (its name in the GLSL, set, binding, descriptor type) and a compute shader's
// workgroup size. Passes then write descriptors by the names the GLSL gives them
// (vk::ShaderWrites, pipeline.hpp), so no binding number is typed in two languages.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan_core.h>

namespace vs::vk {

struct ReflectedBinding {
    std::string name;      ///< the variable's name (a uniform block's instance name, e.g. "mm")
    std::string typeName;  ///< a block's type name (e.g. "Minmax"); "" for images and samplers
    uint32_t set = 0;
    uint32_t binding = 0;
    VkDescriptorType type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
};

struct ShaderReflection {
    std::vector<ReflectedBinding> bindings;      ///< the entry point's, in interface order
    std::array<uint32_t, 3> localSize{0, 0, 0};  ///< compute shaders; 0 otherwise
};

/// Reflects the module; throws vs::Error naming `shaderName` for a malformed module, a
/// descriptor array, or a descriptor type the engine does not push.
ShaderReflection reflectShader(std::string_view shaderName, std::span<const uint32_t> words);

/// The reflection of the engine shader called `name` (cached: each shader is parsed once).
const ShaderReflection& reflectEngineShader(std::string_view name);

}  // namespace vs::vk
