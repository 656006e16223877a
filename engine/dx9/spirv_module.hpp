#pragma once
// A SPIR-V module as SPIRV-Tools' binary parser (spvBinaryParse) sees it, kept in a form the
// DX9 profile checker can query: instructions with their parsed operands, debug names,
// decorations and the definition of every id. Internal to engine/dx9; the checker's public
// interface is spirv_checker.hpp.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <spirv-tools/libspirv.h>
#include <spirv/unified1/spirv.hpp11>

namespace vs::dx9::spirv {

struct Operand {
    uint16_t offset = 0;  ///< in words from the start of the instruction
    uint16_t numWords = 0;
    spv_operand_type_t type = SPV_OPERAND_TYPE_NONE;
};

struct Instruction {
    spv::Op opcode = spv::Op::OpNop;
    uint32_t typeId = 0;
    uint32_t resultId = 0;
    spv_ext_inst_type_t extInstType = SPV_EXT_INST_TYPE_NONE;
    /// The OpFunction this instruction belongs to; 0 at module scope.
    uint32_t function = 0;
    std::vector<uint32_t> words;
    std::vector<Operand> operands;

    /// Word `index` of the instruction (word 0 is the opcode and length); 0 when absent, so
    /// that a query on a short instruction cannot read past it.
    uint32_t word(size_t index) const { return index < words.size() ? words[index] : 0; }
};

class Module {
public:
    /// Parses and validates (Vulkan 1.3 rules) `words`; throws vs::Error naming `shaderName`
    /// and the library's diagnostic when the module is malformed or invalid.
    static Module parse(std::string_view shaderName, std::span<const uint32_t> words);

    std::span<const Instruction> instructions() const { return instructions_; }

    /// The instruction whose result is `id`, or nullptr.
    const Instruction* definition(uint32_t id) const;

    /// The OpName of `id`, or "" when the module carries none.
    std::string_view name(uint32_t id) const;

    /// The first literal of decoration `decoration` on `id` (0 for decorations without one),
    /// or nullopt when `id` is not decorated with it.
    std::optional<uint32_t> decoration(uint32_t id, spv::Decoration decoration) const;

    /// The 32-bit value of an OpConstant or the default of an OpSpecConstant, or nullopt.
    std::optional<uint32_t> constantValue(uint32_t id) const;

    /// One instruction as SPIRV-Tools disassembles it (e.g. "OpCapability Int64"), for
    /// messages only: the checker never decides anything from this text.
    std::string disassemble(const Instruction& instruction) const;

private:
    struct Decoration {
        spv::Decoration decoration;
        uint32_t literal;
    };

    friend struct ParseState;

    std::vector<Instruction> instructions_;
    std::unordered_map<uint32_t, size_t> definitions_;
    std::unordered_map<uint32_t, std::string> names_;
    std::unordered_map<uint32_t, std::vector<Decoration>> decorations_;
    uint32_t version_ = 0;
};

/// The literal string that starts at word `firstWord` of `instruction` (nul-terminated,
/// packed little-endian four characters a word, as SPIR-V stores them).
std::string literalString(const Instruction& instruction, size_t firstWord);

}  // namespace vs::dx9::spirv
