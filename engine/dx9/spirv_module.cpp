#include "dx9/spirv_module.hpp"

#include <exception>
#include <memory>

#include "core/error.hpp"

namespace vs::dx9::spirv {

namespace {

// The engine targets Vulkan 1.3 (glslang --target-env vulkan1.3); the validator accepts every
// SPIR-V version that environment does, 1.0 to 1.6.
constexpr spv_target_env kTargetEnv = SPV_ENV_VULKAN_1_3;

struct ContextDeleter {
    void operator()(spv_context context) const { spvContextDestroy(context); }
};
using Context = std::unique_ptr<std::remove_pointer_t<spv_context>, ContextDeleter>;

struct DiagnosticDeleter {
    void operator()(spv_diagnostic diagnostic) const { spvDiagnosticDestroy(diagnostic); }
};
using Diagnostic = std::unique_ptr<spv_diagnostic_t, DiagnosticDeleter>;

struct TextDeleter {
    void operator()(spv_text text) const { spvTextDestroy(text); }
};
using Text = std::unique_ptr<spv_text_t, TextDeleter>;

Context makeContext() {
    Context context(spvContextCreate(kTargetEnv));
    if (!context) {
        fail("SPIRV-Tools could not create a context for Vulkan 1.3");
    }
    return context;
}

std::string diagnosticText(const Diagnostic& diagnostic, spv_result_t result) {
    if (diagnostic && diagnostic->error) {
        return fmt::format("word {}: {}", diagnostic->position.index, diagnostic->error);
    }
    return fmt::format("SPIRV-Tools result {}", static_cast<int>(result));
}

}  // namespace

// The parser calls back through C function pointers, so nothing may throw across them: a
// failure is kept here and rethrown once spvBinaryParse has returned.
struct ParseState {
    Module* module = nullptr;
    uint32_t currentFunction = 0;
    std::exception_ptr error;

    static spv_result_t onHeader(void* user, spv_endianness_t /*endian*/, uint32_t /*magic*/,
                                 uint32_t version, uint32_t /*generator*/, uint32_t /*idBound*/,
                                 uint32_t /*reserved*/) {
        static_cast<ParseState*>(user)->module->version_ = version;
        return SPV_SUCCESS;
    }

    static spv_result_t onInstruction(void* user, const spv_parsed_instruction_t* parsed) {
        auto* state = static_cast<ParseState*>(user);
        try {
            state->add(*parsed);
            return SPV_SUCCESS;
        } catch (...) {
            state->error = std::current_exception();
            return SPV_ERROR_INTERNAL;
        }
    }

    void add(const spv_parsed_instruction_t& parsed) {
        Instruction instruction;
        instruction.opcode = static_cast<spv::Op>(parsed.opcode);
        instruction.typeId = parsed.type_id;
        instruction.resultId = parsed.result_id;
        instruction.extInstType = parsed.ext_inst_type;
        instruction.words.assign(parsed.words, parsed.words + parsed.num_words);
        instruction.operands.reserve(parsed.num_operands);
        for (uint16_t i = 0; i < parsed.num_operands; ++i) {
            const spv_parsed_operand_t& operand = parsed.operands[i];
            instruction.operands.push_back({operand.offset, operand.num_words, operand.type});
        }

        if (instruction.opcode == spv::Op::OpFunction) {
            currentFunction = instruction.resultId;
        }
        instruction.function = currentFunction;
        if (instruction.opcode == spv::Op::OpFunctionEnd) {
            currentFunction = 0;
        }

        switch (instruction.opcode) {
            case spv::Op::OpName:
                module->names_[instruction.word(1)] = literalString(instruction, 2);
                break;
            case spv::Op::OpDecorate:
                module->decorations_[instruction.word(1)].push_back(
                    {static_cast<spv::Decoration>(instruction.word(2)), instruction.word(3)});
                break;
            default:
                break;
        }
        if (instruction.resultId != 0) {
            module->definitions_[instruction.resultId] = module->instructions_.size();
        }
        module->instructions_.push_back(std::move(instruction));
    }
};

Module Module::parse(std::string_view shaderName, std::span<const uint32_t> words) {
    if (words.empty()) {
        fail("shader '{}': malformed SPIR-V: the module is empty", shaderName);
    }
    Context context = makeContext();

    // Structure first (header, instruction lengths, operands), then the validator's semantic
    // rules, so that the checker only ever reasons about a well-formed, valid module.
    Module module;
    ParseState state;
    state.module = &module;
    spv_diagnostic rawDiagnostic = nullptr;
    spv_result_t result =
        spvBinaryParse(context.get(), &state, words.data(), words.size(), &ParseState::onHeader,
                       &ParseState::onInstruction, &rawDiagnostic);
    Diagnostic diagnostic(rawDiagnostic);
    if (state.error) {
        std::rethrow_exception(state.error);
    }
    if (result != SPV_SUCCESS) {
        fail("shader '{}': malformed SPIR-V ({} words): {}", shaderName, words.size(),
             diagnosticText(diagnostic, result));
    }

    rawDiagnostic = nullptr;
    result = spvValidateBinary(context.get(), words.data(), words.size(), &rawDiagnostic);
    diagnostic.reset(rawDiagnostic);
    if (result != SPV_SUCCESS) {
        fail("shader '{}': invalid SPIR-V for Vulkan 1.3: {}", shaderName,
             diagnosticText(diagnostic, result));
    }
    return module;
}

const Instruction* Module::definition(uint32_t id) const {
    auto found = definitions_.find(id);
    return found == definitions_.end() ? nullptr : &instructions_[found->second];
}

std::string_view Module::name(uint32_t id) const {
    auto found = names_.find(id);
    return found == names_.end() ? std::string_view() : std::string_view(found->second);
}

std::optional<uint32_t> Module::decoration(uint32_t id, spv::Decoration decoration) const {
    auto found = decorations_.find(id);
    if (found == decorations_.end()) {
        return std::nullopt;
    }
    for (const Decoration& entry : found->second) {
        if (entry.decoration == decoration) {
            return entry.literal;
        }
    }
    return std::nullopt;
}

std::optional<uint32_t> Module::constantValue(uint32_t id) const {
    const Instruction* constant = definition(id);
    if (constant == nullptr ||
        (constant->opcode != spv::Op::OpConstant && constant->opcode != spv::Op::OpSpecConstant)) {
        return std::nullopt;
    }
    return constant->word(3);
}

std::string Module::disassemble(const Instruction& instruction) const {
    // A header and the one instruction: enough for the disassembler, which does not validate.
    // The id bound is the largest the specification allows, so that any id the instruction
    // names is in range.
    std::vector<uint32_t> words = {spv::MagicNumber, version_, 0, kDefaultMaxIdBound, 0};
    words.insert(words.end(), instruction.words.begin(), instruction.words.end());

    Context context = makeContext();
    spv_text rawText = nullptr;
    spv_result_t result = spvBinaryToText(context.get(), words.data(), words.size(),
                                          SPV_BINARY_TO_TEXT_OPTION_NO_HEADER, &rawText, nullptr);
    Text text(rawText);
    if (result != SPV_SUCCESS || !text) {
        return fmt::format("opcode {}", static_cast<uint32_t>(instruction.opcode));
    }
    std::string line(text->str, text->length);
    size_t start = line.find_first_not_of(" \t");
    size_t end = line.find_last_not_of(" \t\r\n");
    return start == std::string::npos ? line : line.substr(start, end - start + 1);
}

std::string literalString(const Instruction& instruction, size_t firstWord) {
    std::string text;
    for (size_t i = firstWord; i < instruction.words.size(); ++i) {
        for (int byte = 0; byte < 4; ++byte) {
            auto character = static_cast<char>((instruction.words[i] >> (8 * byte)) & 0xFFu);
            if (character == '\0') {
                return text;
            }
            text.push_back(character);
        }
    }
    return text;
}

}  // namespace vs::dx9::spirv
