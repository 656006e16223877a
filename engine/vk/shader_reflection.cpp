#include "vk/shader_reflection.hpp"

#include <map>
#include <memory>
#include <mutex>

#include "core/error.hpp"
#include "core/shader_library.hpp"
#include "dx9/spirv_module.hpp"

namespace vs::vk {

namespace {

using dx9::spirv::Instruction;
using dx9::spirv::Module;

// The descriptor type behind a variable of `storage` class whose pointee is `type`.
VkDescriptorType descriptorType(std::string_view shader, std::string_view variable,
                                const Module& module, spv::StorageClass storage,
                                const Instruction& type) {
    switch (type.opcode) {
        case spv::Op::OpTypeSampledImage:
            return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        case spv::Op::OpTypeSampler:
            return VK_DESCRIPTOR_TYPE_SAMPLER;
        case spv::Op::OpTypeImage: {
            // Operands: result, sampled type, Dim, Depth, Arrayed, MS, Sampled, format.
            if (static_cast<spv::Dim>(type.word(3)) == spv::Dim::Buffer) {
                return type.word(7) == 2 ? VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER
                                         : VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
            }
            return type.word(7) == 2 ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE
                                     : VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
        }
        case spv::Op::OpTypeStruct:
            if (storage == spv::StorageClass::StorageBuffer ||
                module.decoration(type.resultId, spv::Decoration::BufferBlock)) {
                return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            }
            return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        case spv::Op::OpTypeArray:
        case spv::Op::OpTypeRuntimeArray:
            fail("shader '{}': descriptor '{}' is an array: the engine pushes single descriptors",
                 shader, variable);
        default:
            break;
    }
    fail("shader '{}': descriptor '{}': a resource type the engine does not push (opcode {})",
         shader, variable, static_cast<uint32_t>(type.opcode));
}

}  // namespace

ShaderReflection reflectShader(std::string_view shaderName, std::span<const uint32_t> words) {
    const Module module = Module::parse(shaderName, words);
    ShaderReflection out;
    const Instruction* entry = nullptr;
    for (const Instruction& instruction : module.instructions()) {
        if (instruction.opcode == spv::Op::OpEntryPoint) {
            if (entry != nullptr) {
                fail("shader '{}': more than one entry point", shaderName);
            }
            entry = &instruction;
        }
    }
    if (entry == nullptr) {
        fail("shader '{}': no entry point", shaderName);
    }
    // Operands: execution model, function, name, then the interface: from SPIR-V 1.4 on,
    // every module-scope variable the entry point uses, descriptors included.
    for (size_t i = 3; i < entry->operands.size(); ++i) {
        const uint32_t id = entry->word(entry->operands[i].offset);
        const Instruction* variable = module.definition(id);
        if (variable == nullptr || variable->opcode != spv::Op::OpVariable) {
            continue;
        }
        const auto storage = static_cast<spv::StorageClass>(variable->word(3));
        if (storage != spv::StorageClass::UniformConstant &&
            storage != spv::StorageClass::Uniform && storage != spv::StorageClass::StorageBuffer) {
            continue;
        }
        const Instruction* pointer = module.definition(variable->word(1));
        const Instruction* type =
            pointer != nullptr ? module.definition(pointer->word(3)) : nullptr;
        if (type == nullptr) {
            fail("shader '{}': variable {} has no pointer type", shaderName, id);
        }
        const std::string name(module.name(id));
        const std::optional<uint32_t> binding = module.decoration(id, spv::Decoration::Binding);
        if (!binding) {
            fail("shader '{}': descriptor '{}' has no binding decoration", shaderName, name);
        }
        out.bindings.push_back(
            {.name = name,
             .typeName = type->opcode == spv::Op::OpTypeStruct
                             ? std::string(module.name(type->resultId))
                             : std::string(),
             .set = module.decoration(id, spv::Decoration::DescriptorSet).value_or(0),
             .binding = *binding,
             .type = descriptorType(shaderName, name, module, storage, *type)});
    }
    for (const Instruction& instruction : module.instructions()) {
        const bool literal =
            instruction.opcode == spv::Op::OpExecutionMode &&
            static_cast<spv::ExecutionMode>(instruction.word(2)) == spv::ExecutionMode::LocalSize;
        const bool byId =
            instruction.opcode == spv::Op::OpExecutionModeId &&
            static_cast<spv::ExecutionMode>(instruction.word(2)) == spv::ExecutionMode::LocalSizeId;
        for (size_t axis = 0; axis < 3 && (literal || byId); ++axis) {
            const uint32_t word = instruction.word(3 + axis);
            const std::optional<uint32_t> value = literal ? word : module.constantValue(word);
            if (!value) {
                fail("shader '{}': workgroup size {} is not a constant", shaderName, axis);
            }
            out.localSize[axis] = *value;
        }
    }
    return out;
}

const ShaderReflection& reflectEngineShader(std::string_view name) {
    static std::mutex mutex;
    static std::map<std::string, std::unique_ptr<ShaderReflection>, std::less<>> cache;
    const std::lock_guard lock(mutex);
    auto found = cache.find(name);
    if (found == cache.end()) {
        const ShaderBinary& binary = engineShader(name);
        found = cache
                    .emplace(std::string(name),
                             std::make_unique<ShaderReflection>(reflectShader(name, binary.code)))
                    .first;
    }
    return *found->second;
}

}  // namespace vs::vk
