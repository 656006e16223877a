#pragma once
// Checks compiled SPIR-V against the DX9-class (Shader Model 3.0) profile of the fragment
// path: ../shared/design/dx9-profile.md gives the rules, engine/dx9/README.md says how each is
// checked. The module is read with SPIRV-Tools' binary parser, never from disassembly text.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/shader_library.hpp"

namespace vs::dx9 {

struct Violation {
    /// "<id>: <the sentence of the profile it breaks>", e.g. "texel-fetch: Instructions: no
    /// integer-addressed texel loads ...". The id is stable, for tests and for grepping logs.
    std::string rule;
    /// The offending instruction (opcode name, result id, debug name where the module has an
    /// OpName, what it reads and the function it is in) or binding (set, binding, variable
    /// name, descriptor type).
    std::string detail;
};

struct ShaderReport {
    std::string shader;
    /// The stage of the module's first entry point. Compute stands for every execution model
    /// that is not Vertex or Fragment (and for a module without an entry point): none of them
    /// belongs to the fragment path, and each is reported as a "stage" violation.
    ShaderStage stage = ShaderStage::Fragment;
    /// Instructions inside function bodies, not counting labels, local variable declarations,
    /// function boundaries and debug line markers: the code the GPU runs, so that growth
    /// towards SM3's instruction slots is visible.
    size_t instructionCount = 0;
    std::vector<Violation> violations;

    bool ok() const { return violations.empty(); }
    /// One "shader <name>: <rule>: <detail>" line per violation, or one "shader <name>: ok
    /// (...)" line.
    std::string describe() const;
};

/// Checks one module. Throws vs::Error naming `name` when the SPIR-V is malformed (SPIRV-Tools
/// cannot parse it) or invalid for Vulkan 1.3 (the validator rejects it).
ShaderReport checkShader(std::string_view name, std::span<const uint32_t> spirv);

/// Checks every Vertex- and Fragment-stage shader of `shaders`, in order. Compute shaders are
/// the compute path, which has no DX9 limits, and are skipped. A module whose entry point
/// disagrees with the stage the library gives it is a "stage" violation.
std::vector<ShaderReport> checkFragmentPath(std::span<const ShaderBinary> shaders);

/// One line per shader (name, stage, instruction count, "ok" or the violated rule ids) under a
/// header line, for logs and CI output.
std::string profileTable(std::span<const ShaderReport> reports);

}  // namespace vs::dx9
