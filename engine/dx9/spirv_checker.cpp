#include "dx9/spirv_checker.hpp"

#include <algorithm>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.hpp"
#include "dx9/profile.hpp"
#include "dx9/spirv_module.hpp"
#include "dx9/spirv_rules.hpp"

namespace vs::dx9 {

namespace {

using rules::Rule;
using spirv::Instruction;
using spirv::Module;

std::string_view stageName(ShaderStage stage) {
    switch (stage) {
        case ShaderStage::Vertex:
            return "vertex";
        case ShaderStage::Fragment:
            return "fragment";
        case ShaderStage::Compute:
            return "compute";
    }
    return "unknown";
}

std::string_view executionModelName(spv::ExecutionModel model) {
    using spv::ExecutionModel;
    switch (model) {
        case ExecutionModel::Vertex:
            return "Vertex";
        case ExecutionModel::TessellationControl:
            return "TessellationControl";
        case ExecutionModel::TessellationEvaluation:
            return "TessellationEvaluation";
        case ExecutionModel::Geometry:
            return "Geometry";
        case ExecutionModel::Fragment:
            return "Fragment";
        case ExecutionModel::GLCompute:
            return "GLCompute";
        case ExecutionModel::Kernel:
            return "Kernel";
        case ExecutionModel::TaskNV:
            return "TaskNV";
        case ExecutionModel::MeshNV:
            return "MeshNV";
        case ExecutionModel::TaskEXT:
            return "TaskEXT";
        case ExecutionModel::MeshEXT:
            return "MeshEXT";
        default:
            return "a ray-tracing or vendor model";
    }
}

std::string_view dimName(spv::Dim dim) {
    switch (dim) {
        case spv::Dim::Dim1D:
            return "1D";
        case spv::Dim::Dim2D:
            return "2D";
        case spv::Dim::Dim3D:
            return "3D";
        case spv::Dim::Cube:
            return "Cube";
        case spv::Dim::Rect:
            return "Rect";
        case spv::Dim::Buffer:
            return "Buffer";
        case spv::Dim::SubpassData:
            return "SubpassData";
        default:
            return "other";
    }
}

std::string opcodeName(spv::Op opcode) {
    return fmt::format("Op{}", spvOpcodeString(static_cast<uint32_t>(opcode)));
}

enum class ScalarKind { Int, Float, Bool, Other };

/// A texture variable and how many texture units it takes (array lengths multiplied).
struct TextureBinding {
    uint32_t variable;
    uint32_t count;
    bool unsized;
};

class Checker {
public:
    Checker(std::string_view name, const Module& module) : module_(module) {
        report_.shader = std::string(name);
    }

    ShaderReport run() {
        checkEntryPoints();
        for (const Instruction& instruction : module_.instructions()) {
            checkModuleLevel(instruction);
            checkCode(instruction);
        }
        checkVariables();
        countInstructions();
        return std::move(report_);
    }

private:
    void add(const Rule& rule, std::string detail) {
        report_.violations.push_back(
            {fmt::format("{}: {}", rule.id, rule.sentence), std::move(detail)});
    }

    const Instruction* type(uint32_t id) const { return module_.definition(id); }

    /// "%12 'name'" or "%12" when the module has no OpName for the id.
    std::string idText(uint32_t id) const {
        std::string_view name = module_.name(id);
        return name.empty() ? fmt::format("%{}", id) : fmt::format("%{} '{}'", id, name);
    }

    /// 'name' of a variable, or of its block type for an anonymous uniform block.
    std::string variableText(const Instruction& variable) const {
        std::string_view name = module_.name(variable.resultId);
        if (name.empty()) {
            if (const Instruction* pointer = type(variable.typeId)) {
                name = module_.name(baseType(pointer->word(3)));
            }
        }
        return name.empty() ? fmt::format("%{}", variable.resultId) : fmt::format("'{}'", name);
    }

    /// The name a value comes from: follows loads, access chains and image/sampler plumbing
    /// back to a named id (usually a variable), so "OpImageFetch %20" can say which texture.
    std::string_view originName(uint32_t id) const {
        for (int depth = 0; depth < 16 && id != 0; ++depth) {
            std::string_view name = module_.name(id);
            if (!name.empty()) {
                return name;
            }
            const Instruction* definition = module_.definition(id);
            if (definition == nullptr) {
                return {};
            }
            switch (definition->opcode) {
                case spv::Op::OpLoad:
                case spv::Op::OpAccessChain:
                case spv::Op::OpInBoundsAccessChain:
                case spv::Op::OpPtrAccessChain:
                case spv::Op::OpCopyObject:
                case spv::Op::OpImage:
                case spv::Op::OpSampledImage:
                case spv::Op::OpImageTexelPointer:
                    id = definition->word(3);
                    break;
                default:
                    return {};
            }
        }
        return {};
    }

    /// "OpImageFetch %25 on 'uDensity' in main": what the instruction is, what it reads
    /// or writes (named origins of its id operands) and where it is.
    std::string instructionText(const Instruction& instruction) const {
        std::string text = opcodeName(instruction.opcode);
        if (instruction.resultId != 0) {
            text += " " + idText(instruction.resultId);
        }
        std::vector<std::string_view> origins;
        for (const spirv::Operand& operand : instruction.operands) {
            if (operand.type != SPV_OPERAND_TYPE_ID) {
                continue;
            }
            std::string_view origin = originName(instruction.word(operand.offset));
            if (!origin.empty() &&
                std::find(origins.begin(), origins.end(), origin) == origins.end()) {
                origins.push_back(origin);
            }
        }
        for (size_t i = 0; i < origins.size(); ++i) {
            text += fmt::format("{}'{}'", i == 0 ? " on " : ", ", origins[i]);
        }
        if (instruction.function != 0) {
            std::string_view function = module_.name(instruction.function);
            text += function.empty() ? fmt::format(" in function %{}", instruction.function)
                                     : fmt::format(" in {}", function);
        }
        return text;
    }

    /// Strips arrays off `typeId`, multiplying their lengths into `count`.
    uint32_t baseType(uint32_t typeId, uint32_t* count = nullptr, bool* unsized = nullptr) const {
        for (int depth = 0; depth < 16; ++depth) {
            const Instruction* definition = type(typeId);
            if (definition == nullptr) {
                break;
            }
            if (definition->opcode == spv::Op::OpTypeArray) {
                if (count != nullptr) {
                    // A length that is not a plain constant (a spec-constant expression)
                    // counts as one: the checker cannot know it, and says so in the README.
                    *count *= module_.constantValue(definition->word(3)).value_or(1);
                }
            } else if (definition->opcode == spv::Op::OpTypeRuntimeArray) {
                if (unsized != nullptr) {
                    *unsized = true;
                }
            } else {
                break;
            }
            typeId = definition->word(2);
        }
        return typeId;
    }

    ScalarKind scalarKind(uint32_t typeId) const {
        for (int depth = 0; depth < 16; ++depth) {
            const Instruction* definition = type(typeId);
            if (definition == nullptr) {
                return ScalarKind::Other;
            }
            switch (definition->opcode) {
                case spv::Op::OpTypeInt:
                    return ScalarKind::Int;
                case spv::Op::OpTypeFloat:
                    return ScalarKind::Float;
                case spv::Op::OpTypeBool:
                    return ScalarKind::Bool;
                case spv::Op::OpTypeVector:
                case spv::Op::OpTypeMatrix:
                case spv::Op::OpTypeArray:
                case spv::Op::OpTypeRuntimeArray:
                    typeId = definition->word(2);
                    break;
                default:
                    return ScalarKind::Other;
            }
        }
        return ScalarKind::Other;
    }

    /// Interface locations a type takes: one per scalar or vector, one per matrix column.
    uint32_t locationCount(uint32_t typeId) const {
        const Instruction* definition = type(typeId);
        if (definition == nullptr) {
            return 1;
        }
        switch (definition->opcode) {
            case spv::Op::OpTypeMatrix:
                return definition->word(3);
            case spv::Op::OpTypeArray:
                return module_.constantValue(definition->word(3)).value_or(1) *
                       locationCount(definition->word(2));
            case spv::Op::OpTypeStruct: {
                uint32_t total = 0;
                for (size_t i = 2; i < definition->words.size(); ++i) {
                    total += locationCount(definition->words[i]);
                }
                return total;
            }
            default:
                return 1;
        }
    }

    /// "set 0 binding 3 'uScatter'", or just the name for push constants and interface
    /// variables, which have no descriptor binding.
    std::string bindingText(const Instruction& variable) const {
        std::optional<uint32_t> set =
            module_.decoration(variable.resultId, spv::Decoration::DescriptorSet);
        std::optional<uint32_t> binding =
            module_.decoration(variable.resultId, spv::Decoration::Binding);
        if (!set && !binding) {
            return variableText(variable);
        }
        return fmt::format("set {} binding {} {}", set.value_or(0), binding.value_or(0),
                           variableText(variable));
    }

    void checkEntryPoints() {
        bool first = true;
        for (const Instruction& instruction : module_.instructions()) {
            if (instruction.opcode != spv::Op::OpEntryPoint) {
                continue;
            }
            auto model = static_cast<spv::ExecutionModel>(instruction.word(1));
            ShaderStage stage = ShaderStage::Compute;
            if (model == spv::ExecutionModel::Vertex) {
                stage = ShaderStage::Vertex;
                hasVertex_ = true;
            } else if (model == spv::ExecutionModel::Fragment) {
                stage = ShaderStage::Fragment;
                hasFragment_ = true;
            } else {
                add(rules::kStage, fmt::format("OpEntryPoint {} '{}'", executionModelName(model),
                                               spirv::literalString(instruction, 3)));
            }
            if (first) {
                report_.stage = stage;
                first = false;
            }
        }
        if (first) {
            report_.stage = ShaderStage::Compute;
            add(rules::kStage, "no OpEntryPoint: the module has no vertex or fragment stage");
        }
    }

    /// Capabilities, extensions and types: everything outside functions that is not a
    /// variable.
    void checkModuleLevel(const Instruction& instruction) {
        switch (instruction.opcode) {
            case spv::Op::OpCapability:
                if (!rules::isCapabilityAllowed(
                        static_cast<spv::Capability>(instruction.word(1)))) {
                    add(rules::kCapability, module_.disassemble(instruction));
                }
                break;
            case spv::Op::OpExtension: {
                std::string extension = spirv::literalString(instruction, 1);
                if (!rules::isExtensionAllowed(extension)) {
                    add(rules::kExtension, fmt::format("OpExtension \"{}\"", extension));
                }
                break;
            }
            case spv::Op::OpExtInstImport: {
                std::string set = spirv::literalString(instruction, 2);
                if (!rules::isExtInstSetAllowed(set)) {
                    add(rules::kExtension, fmt::format("OpExtInstImport {} \"{}\"",
                                                       idText(instruction.resultId), set));
                }
                break;
            }
            case spv::Op::OpTypeInt:
            case spv::Op::OpTypeFloat:
                if (instruction.word(2) == 64) {
                    add(rules::k64Bit,
                        fmt::format("{} {} width 64{}", opcodeName(instruction.opcode),
                                    idText(instruction.resultId),
                                    instruction.opcode == spv::Op::OpTypeInt
                                        ? (instruction.word(3) != 0 ? " (signed)" : " (unsigned)")
                                        : ""));
                }
                break;
            default:
                break;
        }
    }

    /// Instructions whose opcode or operands break a rule, wherever they are.
    void checkCode(const Instruction& instruction) {
        if (const Rule* rule = rules::ruleForOpcode(instruction.opcode)) {
            add(*rule, instructionText(instruction));
        }
        switch (instruction.opcode) {
            case spv::Op::OpExtInst:
                if (instruction.extInstType == SPV_EXT_INST_TYPE_GLSL_STD_450 &&
                    rules::isBitManipulationExtInst(instruction.word(4))) {
                    add(rules::kBitwise,
                        fmt::format("{} (GLSL.std.450 instruction {})",
                                    instructionText(instruction), instruction.word(4)));
                }
                break;
            case spv::Op::OpBitcast: {
                // int <-> uint casts are legal loop-counter arithmetic; float <-> integer is
                // floatBitsToInt and friends, which needs bit-level registers SM3 lacks.
                const Instruction* operand = module_.definition(instruction.word(3));
                ScalarKind to = scalarKind(instruction.typeId);
                ScalarKind from = operand ? scalarKind(operand->typeId) : ScalarKind::Other;
                if ((to == ScalarKind::Float && from == ScalarKind::Int) ||
                    (to == ScalarKind::Int && from == ScalarKind::Float)) {
                    add(rules::kBitwise,
                        fmt::format("{} reinterprets {} bits as {}", instructionText(instruction),
                                    from == ScalarKind::Int ? "integer" : "float",
                                    to == ScalarKind::Int ? "integer" : "float"));
                }
                break;
            }
            default:
                break;
        }
        checkImageOperands(instruction);
    }

    void checkImageOperands(const Instruction& instruction) {
        struct OffsetOperand {
            spv::ImageOperandsMask bit;
            std::string_view name;
        };
        constexpr OffsetOperand kOffsets[] = {
            {spv::ImageOperandsMask::Offset, "Offset"},
            {spv::ImageOperandsMask::ConstOffset, "ConstOffset"},
            {spv::ImageOperandsMask::ConstOffsets, "ConstOffsets"},
            {spv::ImageOperandsMask::Offsets, "Offsets"},
        };
        for (const spirv::Operand& operand : instruction.operands) {
            if (operand.type != SPV_OPERAND_TYPE_IMAGE &&
                operand.type != SPV_OPERAND_TYPE_OPTIONAL_IMAGE) {
                continue;
            }
            uint32_t mask = instruction.word(operand.offset);
            std::vector<std::string_view> used;
            for (const OffsetOperand& offset : kOffsets) {
                if ((mask & static_cast<uint32_t>(offset.bit)) != 0) {
                    used.push_back(offset.name);
                }
            }
            if (!used.empty()) {
                add(rules::kTexelOffset,
                    fmt::format("{} with image operand {}", instructionText(instruction),
                                fmt::join(used, ", ")));
            }
        }
    }

    void checkVariables() {
        std::vector<TextureBinding> textures;
        std::vector<const Instruction*> outputs;
        for (const Instruction& variable : module_.instructions()) {
            if (variable.opcode != spv::Op::OpVariable || variable.function != 0) {
                continue;
            }
            const Instruction* pointer = type(variable.typeId);
            uint32_t pointee = pointer ? pointer->word(3) : 0;
            auto storage = static_cast<spv::StorageClass>(variable.word(3));
            switch (storage) {
                case spv::StorageClass::UniformConstant:
                    checkDescriptor(variable, pointee, textures);
                    break;
                case spv::StorageClass::Uniform: {
                    const Instruction* block = type(baseType(pointee));
                    if (block &&
                        module_.decoration(block->resultId, spv::Decoration::BufferBlock)) {
                        add(rules::kStorageBuffer,
                            fmt::format("{} (storage buffer: Uniform + BufferBlock)",
                                        bindingText(variable)));
                    }
                    break;
                }
                case spv::StorageClass::StorageBuffer:
                    add(rules::kStorageBuffer,
                        fmt::format("{} (storage buffer: StorageBuffer storage class)",
                                    bindingText(variable)));
                    break;
                case spv::StorageClass::Input:
                    if (module_.decoration(variable.resultId, spv::Decoration::BuiltIn) ==
                        static_cast<uint32_t>(spv::BuiltIn::HelperInvocation)) {
                        add(rules::kDemote, fmt::format("{} (Input, BuiltIn HelperInvocation)",
                                                        variableText(variable)));
                    }
                    break;
                case spv::StorageClass::Output:
                    outputs.push_back(&variable);
                    break;
                case spv::StorageClass::PushConstant:
                case spv::StorageClass::Private:
                    break;
                default:
                    add(rules::kStorageClass, fmt::format("{} ({})", variableText(variable),
                                                          module_.disassemble(variable)));
                    break;
            }
        }
        checkTextureCount(textures);
        if (hasFragment_) {
            checkFragmentOutputs(outputs);
        }
    }

    void checkDescriptor(const Instruction& variable, uint32_t pointee,
                         std::vector<TextureBinding>& textures) {
        uint32_t count = 1;
        bool unsized = false;
        const Instruction* base = type(baseType(pointee, &count, &unsized));
        if (base == nullptr) {
            return;
        }
        std::string array = unsized ? "[]" : count > 1 ? fmt::format("[{}]", count) : "";
        if (base->opcode == spv::Op::OpTypeSampler) {
            return;  // samplers are sampling state, not texture units
        }
        bool combined = base->opcode == spv::Op::OpTypeSampledImage;
        const Instruction* image = combined ? type(base->word(2)) : base;
        if (image == nullptr || image->opcode != spv::Op::OpTypeImage) {
            add(rules::kDescriptorType,
                fmt::format("{}{} ({})", bindingText(variable), array, opcodeName(base->opcode)));
            return;
        }
        auto dim = static_cast<spv::Dim>(image->word(3));
        uint32_t sampled = image->word(7);
        std::string imageText = fmt::format("OpTypeImage {} Dim {} Sampled {}",
                                            idText(image->resultId), dimName(dim), sampled);
        if (dim == spv::Dim::Buffer) {
            add(rules::kTexelBuffer,
                fmt::format("{}{} ({} texel buffer, {})", bindingText(variable), array,
                            sampled == 2 ? "storage" : "uniform", imageText));
        } else if (dim == spv::Dim::SubpassData) {
            add(rules::kInputAttachment, fmt::format("{}{} (input attachment, {})",
                                                     bindingText(variable), array, imageText));
        } else if (sampled != 1) {
            // Sampled 0 ("known at run time") may be a storage image, so it is refused too.
            add(rules::kStorageImage,
                fmt::format("{}{} (storage image, {})", bindingText(variable), array, imageText));
        } else {
            textures.push_back({variable.resultId, count, unsized});
            if (image->word(5) != 0 || image->word(6) != 0) {
                add(rules::kTextureType,
                    fmt::format("{}{} ({}{}{})", bindingText(variable), array, imageText,
                                image->word(5) != 0 ? " Arrayed" : "",
                                image->word(6) != 0 ? " MS" : ""));
            }
            if (scalarKind(image->word(2)) == ScalarKind::Int) {
                add(rules::kIntegerFormat,
                    fmt::format("{}{} ({} with an integer sampled type)", bindingText(variable),
                                array, combined ? "combined image sampler" : "sampled image"));
            }
        }
    }

    void checkTextureCount(const std::vector<TextureBinding>& textures) {
        uint32_t total = 0;
        std::string list;
        for (const TextureBinding& texture : textures) {
            const Instruction* variable = module_.definition(texture.variable);
            std::string binding = variable ? bindingText(*variable) : idText(texture.variable);
            if (texture.unsized) {
                add(rules::kTextureCount,
                    fmt::format("{}[] is an unsized texture array: its size cannot be bounded",
                                binding));
            }
            total += texture.count;
            list += fmt::format("{}{}{}", list.empty() ? "" : ", ", binding,
                                texture.count > 1 ? fmt::format(" x{}", texture.count) : "");
        }
        // Declared textures count, used or not: the descriptor layout binds them all.
        auto check = [&](bool present, uint32_t limit, std::string_view stage) {
            if (present && total > limit) {
                add(rules::kTextureCount, fmt::format("{} textures in a {} shader (limit {}): {}",
                                                      total, stage, limit, list));
            }
        };
        check(hasFragment_, kMaxFragmentTextures, "fragment");
        check(hasVertex_, kMaxVertexTextures, "vertex");
    }

    void checkFragmentOutputs(const std::vector<const Instruction*>& outputs) {
        std::set<uint32_t> locations;
        for (const Instruction* output : outputs) {
            if (auto location = module_.decoration(output->resultId, spv::Decoration::Location)) {
                const Instruction* pointer = type(output->typeId);
                uint32_t span = pointer ? locationCount(pointer->word(3)) : 1;
                for (uint32_t i = 0; i < span; ++i) {
                    locations.insert(*location + i);
                }
            }
        }
        for (const Instruction* output : outputs) {
            const Instruction* pointer = type(output->typeId);
            uint32_t pointee = pointer ? pointer->word(3) : 0;
            if (auto builtIn = module_.decoration(output->resultId, spv::Decoration::BuiltIn)) {
                if (*builtIn != static_cast<uint32_t>(spv::BuiltIn::FragDepth)) {
                    add(rules::kFragmentWrites,
                        fmt::format("{} (Output, BuiltIn {})", variableText(*output), *builtIn));
                }
                continue;
            }
            auto location = module_.decoration(output->resultId, spv::Decoration::Location);
            if (!location) {
                continue;
            }
            // Attachments are indexed by location, so a location past COLOR3 is an attachment
            // DX9 does not have, however few outputs there are.
            uint32_t last = *location + locationCount(pointee) - 1;
            if (last >= kMaxColorAttachments) {
                add(rules::kColorOutputs,
                    fmt::format("{} at location {} ({} colour outputs at locations {}; limit {})",
                                variableText(*output), *location, locations.size(),
                                fmt::join(locations, ","), kMaxColorAttachments));
            }
            if (scalarKind(pointee) == ScalarKind::Int) {
                add(rules::kIntegerFormat, fmt::format("{} at location {} is an integer colour "
                                                       "output",
                                                       variableText(*output), *location));
            }
        }
    }

    void countInstructions() {
        size_t count = 0;
        for (const Instruction& instruction : module_.instructions()) {
            if (instruction.function == 0) {
                continue;
            }
            switch (instruction.opcode) {
                case spv::Op::OpFunction:
                case spv::Op::OpFunctionParameter:
                case spv::Op::OpFunctionEnd:
                case spv::Op::OpLabel:
                case spv::Op::OpVariable:
                case spv::Op::OpLine:
                case spv::Op::OpNoLine:
                case spv::Op::OpNop:
                    break;
                case spv::Op::OpExtInst:
                    // Non-semantic debug instructions (-gV) describe code; they are not code.
                    if (instruction.extInstType == SPV_EXT_INST_TYPE_GLSL_STD_450) {
                        ++count;
                    }
                    break;
                default:
                    ++count;
                    break;
            }
        }
        report_.instructionCount = count;
    }

    const Module& module_;
    ShaderReport report_;
    bool hasVertex_ = false;
    bool hasFragment_ = false;
};

}  // namespace

std::string ShaderReport::describe() const {
    if (ok()) {
        return fmt::format("shader {}: ok ({}, {} instructions)\n", shader, stageName(stage),
                           instructionCount);
    }
    std::string text;
    for (const Violation& violation : violations) {
        text += fmt::format("shader {}: {}: {}\n", shader, violation.rule, violation.detail);
    }
    return text;
}

ShaderReport checkShader(std::string_view name, std::span<const uint32_t> spirv) {
    Module module = Module::parse(name, spirv);
    return Checker(name, module).run();
}

std::vector<ShaderReport> checkFragmentPath(std::span<const ShaderBinary> shaders) {
    std::vector<ShaderReport> reports;
    for (const ShaderBinary& shader : shaders) {
        if (shader.stage != ShaderStage::Vertex && shader.stage != ShaderStage::Fragment) {
            continue;
        }
        ShaderReport report = checkShader(shader.name, shader.code);
        if (report.stage != shader.stage) {
            report.violations.push_back(
                {fmt::format("{}: {}", rules::kStage.id, rules::kStage.sentence),
                 fmt::format("the library lists it as a {} shader but its entry point is {}",
                             stageName(shader.stage), stageName(report.stage))});
        }
        reports.push_back(std::move(report));
    }
    return reports;
}

std::string profileTable(std::span<const ShaderReport> reports) {
    size_t nameWidth = 6;
    for (const ShaderReport& report : reports) {
        nameWidth = std::max(nameWidth, report.shader.size());
    }
    std::string table = fmt::format("{:<{}}  {:<8}  {:>12}  {}\n", "shader", nameWidth, "stage",
                                    "instructions", "dx9 profile");
    for (const ShaderReport& report : reports) {
        std::string verdict = "ok";
        if (!report.ok()) {
            std::vector<std::string_view> ids;
            for (const Violation& violation : report.violations) {
                std::string_view id =
                    std::string_view(violation.rule).substr(0, violation.rule.find(':'));
                if (std::find(ids.begin(), ids.end(), id) == ids.end()) {
                    ids.push_back(id);
                }
            }
            verdict = fmt::format("{} violation{}: {}", report.violations.size(),
                                  report.violations.size() == 1 ? "" : "s", fmt::join(ids, ", "));
        }
        table += fmt::format("{:<{}}  {:<8}  {:>12}  {}\n", report.shader, nameWidth,
                             stageName(report.stage), report.instructionCount, verdict);
    }
    return table;
}

}  // namespace vs::dx9
