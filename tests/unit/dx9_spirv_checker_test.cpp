// The DX9 profile checker (engine/dx9/spirv_checker.hpp) on the engine's shaders, on legal
// DX9-class shaders (tests/shaders/dx9_ok/) and on one deliberate violation per rule
// (tests/shaders/dx9_violations/), plus malformed and hand-assembled modules.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <spirv-tools/libspirv.h>

#include "core/error.hpp"
#include "core/shader_library.hpp"
#include "dx9/spirv_checker.hpp"
#include "test_shaders.hpp"

namespace vs::dx9 {
namespace {

constexpr std::string_view kOkFolder = "dx9_ok/";
constexpr std::string_view kViolationFolder = "dx9_violations/";

std::vector<ShaderBinary> testShadersUnder(std::string_view folder) {
    std::vector<ShaderBinary> shaders;
    for (const ShaderBinary& shader : testShaders()) {
        if (shader.name.substr(0, folder.size()) == folder) {
            shaders.push_back(shader);
        }
    }
    return shaders;
}

const ShaderBinary& testShader(std::string_view name) {
    for (const ShaderBinary& shader : testShaders()) {
        if (shader.name == name) {
            return shader;
        }
    }
    fail("test shader '{}' was not built (tests/shaders/{}.glsl)", name, name);
}

std::string ruleId(const Violation& violation) {
    return violation.rule.substr(0, violation.rule.find(':'));
}

bool contains(std::string_view text, std::string_view part) {
    return text.find(part) != std::string_view::npos;
}

/// One rule a shader must break, and what the detail must name (instruction or binding).
struct ExpectedViolation {
    std::string rule;
    std::vector<std::string> detailParts;
};

struct ViolationCase {
    std::string shader;
    std::vector<ExpectedViolation> expected;
};

std::ostream& operator<<(std::ostream& out, const ViolationCase& c) {
    return out << c.shader;
}

/// Checks that `report` breaks exactly the expected rules, that each expected rule has a
/// violation whose detail names every part, and that describe() says all of it.
void expectViolations(const ShaderReport& report, const std::vector<ExpectedViolation>& expected) {
    std::string described = report.describe();
    EXPECT_FALSE(report.ok()) << described;

    std::set<std::string> expectedIds;
    for (const ExpectedViolation& want : expected) {
        expectedIds.insert(want.rule);
        bool found = false;
        for (const Violation& violation : report.violations) {
            if (ruleId(violation) != want.rule) {
                continue;
            }
            EXPECT_GT(violation.rule.size(), want.rule.size() + 10)
                << "rule '" << violation.rule << "' carries no sentence of the profile";
            bool namesAll = std::all_of(
                want.detailParts.begin(), want.detailParts.end(),
                [&](const std::string& part) { return contains(violation.detail, part); });
            if (namesAll) {
                found = true;
                std::string line =
                    "shader " + report.shader + ": " + violation.rule + ": " + violation.detail;
                EXPECT_TRUE(contains(described, line)) << described;
            }
        }
        EXPECT_TRUE(found) << "no '" << want.rule << "' violation naming all of ["
                           << ::testing::PrintToString(want.detailParts) << "] in:\n"
                           << described;
        for (const std::string& part : want.detailParts) {
            EXPECT_TRUE(contains(described, part)) << described;
        }
        EXPECT_TRUE(contains(described, "shader " + report.shader + ": " + want.rule + ": "))
            << described;
    }

    std::set<std::string> actualIds;
    for (const Violation& violation : report.violations) {
        actualIds.insert(ruleId(violation));
    }
    EXPECT_EQ(actualIds, expectedIds) << described;
}

// clang-format off
const std::vector<ViolationCase> kViolationCases = {
    // The four the issue names.
    {"dx9_violations/texel_fetch.frag",
     {{"texel-fetch", {"OpImageFetch", "'uDensity'", "in main"}}}},
    {"dx9_violations/storage_image.frag",
     {{"storage-image", {"set 0 binding 3", "'uScatter'", "storage image", "Sampled 2"}},
      {"image-read-write", {"OpImageWrite", "'uScatter'"}}}},
    {"dx9_violations/bitwise_and.frag",
     {{"bitwise", {"OpBitwiseAnd", "'vFlags'", "'pc'"}}}},
    {"dx9_violations/shift.frag",
     {{"bitwise", {"OpShiftLeftLogical", "'vLayer'"}}}},
    {"dx9_violations/texture_size.frag",
     {{"image-query", {"OpImageQuerySizeLod", "'uShadowMap'"}},
      {"capability", {"OpCapability ImageQuery"}}}},
    // Descriptor types.
    {"dx9_violations/storage_buffer.frag",
     {{"storage-buffer", {"set 0 binding 1", "'bSamples'", "storage buffer"}}}},
    {"dx9_violations/texel_buffer.frag",
     {{"texel-buffer", {"set 0 binding 4", "'uTable'", "uniform texel buffer"}},
      {"texel-fetch", {"OpImageFetch", "'uTable'"}},
      {"capability", {"OpCapability SampledBuffer"}}}},
    {"dx9_violations/input_attachment.frag",
     {{"input-attachment", {"set 0 binding 5", "'uPrevious'", "SubpassData"}},
      {"image-read-write", {"OpImageRead", "'uPrevious'"}},
      {"capability", {"OpCapability InputAttachment"}}}},
    // Instructions.
    {"dx9_violations/atomic.frag",
     {{"atomic", {"OpAtomicIAdd", "'bCounter'"}},
      {"storage-buffer", {"set 0 binding 2", "'bCounter'"}}}},
    {"dx9_violations/subgroup.frag",
     {{"subgroup", {"OpGroupNonUniformFAdd", "'vDensity'"}},
      {"capability", {"OpCapability GroupNonUniform"}},
      {"capability", {"OpCapability GroupNonUniformArithmetic"}}}},
    {"dx9_violations/demote.frag",
     {{"demote", {"OpDemoteToHelperInvocation", "in main"}},
      {"capability", {"OpCapability DemoteToHelperInvocation"}},
      {"extension", {"SPV_EXT_demote_to_helper_invocation"}}}},
    {"dx9_violations/helper_invocation.frag",
     {{"demote", {"'gl_HelperInvocation'", "HelperInvocation"}}}},
    {"dx9_violations/int64.frag",
     {{"64-bit", {"OpTypeInt", "width 64"}},
      {"capability", {"OpCapability Int64"}}}},
    {"dx9_violations/float64.frag",
     {{"64-bit", {"OpTypeFloat", "width 64"}},
      {"capability", {"OpCapability Float64"}}}},
    {"dx9_violations/float_bits.frag",
     {{"bitwise", {"OpBitcast", "float bits as integer", "'vDepth'"}}}},
    {"dx9_violations/gather.frag",
     {{"gather", {"OpImageGather", "'uDepth'"}}}},
    {"dx9_violations/texel_offset.frag",
     {{"texel-offset", {"OpImageSampleExplicitLod", "'uColor'", "ConstOffset"}}}},
    {"dx9_violations/texture_array.frag",
     {{"texture-type", {"set 0 binding 6", "'uCascades'", "Arrayed"}}}},
    {"dx9_violations/multisampled.frag",
     {{"texture-type", {"set 0 binding 0", "'uSamples'", "MS"}},
      {"texel-fetch", {"OpImageFetch", "'uSamples'"}}}},
    // Limits and formats.
    {"dx9_violations/too_many_textures.frag",
     {{"texture-count", {"17 textures", "fragment", "limit 16", "'uSlices' x16", "'uExtra'"}}}},
    {"dx9_violations/too_many_textures.vert",
     {{"texture-count", {"5 textures", "vertex", "limit 4", "'uHeight' x5"}}}},
    {"dx9_violations/five_outputs.frag",
     {{"color-outputs", {"'outExtra'", "location 4", "5 colour outputs"}}}},
    {"dx9_violations/integer_texture.frag",
     {{"integer-format", {"set 0 binding 0", "'uIds'", "integer sampled type"}},
      {"integer-format", {"'outIds'", "integer colour output"}}}},
    // Stages: checkShader refuses it; checkFragmentPath skips it (compute path).
    {"dx9_violations/compute.comp",
     {{"stage", {"OpEntryPoint GLCompute", "'main'"}},
      {"storage-buffer", {"'bData'"}}}},
};
// clang-format on

class Dx9CheckerViolations : public ::testing::TestWithParam<ViolationCase> {};

TEST_P(Dx9CheckerViolations, RejectedWithRuleAndOffender) {
    const ViolationCase& c = GetParam();
    const ShaderBinary& shader = testShader(c.shader);
    ShaderReport report = checkShader(shader.name, shader.code);
    EXPECT_EQ(report.shader, c.shader);
    expectViolations(report, c.expected);
}

INSTANTIATE_TEST_SUITE_P(Dx9, Dx9CheckerViolations, ::testing::ValuesIn(kViolationCases),
                         [](const ::testing::TestParamInfo<ViolationCase>& paramInfo) {
                             std::string name =
                                 paramInfo.param.shader.substr(kViolationFolder.size());
                             std::replace(name.begin(), name.end(), '.', '_');
                             return name;
                         });

TEST(Dx9CheckerViolationsCoverage, EveryViolationShaderHasACaseAndEveryCaseAShader) {
    std::set<std::string> cased;
    for (const ViolationCase& c : kViolationCases) {
        cased.insert(c.shader);
        EXPECT_NO_THROW(testShader(c.shader));
    }
    std::vector<ShaderBinary> built = testShadersUnder(kViolationFolder);
    EXPECT_EQ(built.size(), kViolationCases.size());
    for (const ShaderBinary& shader : built) {
        EXPECT_TRUE(cased.count(std::string(shader.name)))
            << shader.name << " has no expectation in kViolationCases";
    }
}

TEST(Dx9CheckerViolationsCoverage, FragmentPathRejectsEveryVertexAndFragmentViolation) {
    std::vector<ShaderBinary> built = testShadersUnder(kViolationFolder);
    size_t compute = std::count_if(built.begin(), built.end(), [](const ShaderBinary& s) {
        return s.stage == ShaderStage::Compute;
    });
    ASSERT_GT(compute, 0u) << "the compute violation should exist to prove it is skipped";

    std::vector<ShaderReport> reports = checkFragmentPath(built);
    EXPECT_EQ(reports.size(), built.size() - compute);
    for (const ShaderReport& report : reports) {
        EXPECT_NE(report.stage, ShaderStage::Compute) << report.shader;
        EXPECT_FALSE(report.ok()) << report.shader << " passed the profile";
    }
}

TEST(Dx9CheckerEngine, EveryFragmentPathEngineShaderPasses) {
    std::span<const ShaderBinary> shaders = engineShaders();
    size_t fragmentPath = std::count_if(shaders.begin(), shaders.end(), [](const ShaderBinary& s) {
        return s.stage == ShaderStage::Vertex || s.stage == ShaderStage::Fragment;
    });
    std::vector<ShaderReport> reports = checkFragmentPath(shaders);
    ASSERT_EQ(reports.size(), fragmentPath);
    for (const ShaderReport& report : reports) {
        EXPECT_TRUE(report.ok()) << report.describe();
        EXPECT_GT(report.instructionCount, 0u) << report.shader;
    }
    // The table is the growth record CI logs show; print it even when everything passes.
    std::cout << profileTable(reports);
}

TEST(Dx9CheckerOk, LegalDx9ShadersPass) {
    std::vector<ShaderBinary> shaders = testShadersUnder(kOkFolder);
    // The set must keep covering both stages, or the engine test above could pass vacuously
    // while the checker has started rejecting legal code.
    ASSERT_GE(shaders.size(), 4u);
    EXPECT_TRUE(std::any_of(shaders.begin(), shaders.end(),
                            [](const ShaderBinary& s) { return s.stage == ShaderStage::Vertex; }));
    EXPECT_TRUE(std::any_of(shaders.begin(), shaders.end(), [](const ShaderBinary& s) {
        return s.stage == ShaderStage::Fragment;
    }));

    std::vector<ShaderReport> reports = checkFragmentPath(shaders);
    ASSERT_EQ(reports.size(), shaders.size());
    for (size_t i = 0; i < reports.size(); ++i) {
        EXPECT_EQ(reports[i].shader, shaders[i].name);
        EXPECT_EQ(reports[i].stage, shaders[i].stage) << reports[i].shader;
        EXPECT_TRUE(reports[i].ok()) << reports[i].describe();
        EXPECT_GT(reports[i].instructionCount, 0u) << reports[i].shader;
        EXPECT_EQ(reports[i].describe(),
                  "shader " + reports[i].shader + ": ok (" +
                      (reports[i].stage == ShaderStage::Vertex ? "vertex" : "fragment") + ", " +
                      std::to_string(reports[i].instructionCount) + " instructions)\n");
    }
}

TEST(Dx9CheckerOk, StageMismatchWithTheLibraryIsAViolation) {
    const ShaderBinary& fragment = testShader("dx9_ok/gbuffer_mrt.frag");
    ShaderBinary mislabelled{fragment.name, ShaderStage::Vertex, fragment.code};
    std::vector<ShaderReport> reports = checkFragmentPath(std::span(&mislabelled, 1));
    ASSERT_EQ(reports.size(), 1u);
    expectViolations(reports[0], {{"stage", {"vertex shader", "entry point is fragment"}}});
}

// Truncating a module anywhere must throw, naming the shader: inside the header, inside an
// instruction (the parser runs out of words) and at an instruction boundary (the parser is
// satisfied, the validator is not).
TEST(Dx9CheckerMalformed, TruncatedModuleThrowsNamingTheShader) {
    std::span<const uint32_t> code = testShader("dx9_ok/gbuffer_mrt.frag").code;
    ASSERT_GT(code.size(), 5u);

    // The first instruction longer than one word, cut one word into it.
    size_t cutInside = 0;
    for (size_t at = 5; at < code.size(); at += code[at] >> 16) {
        ASSERT_GT(code[at] >> 16, 0u) << "zero-length instruction in a compiled shader";
        if ((code[at] >> 16) > 1) {
            cutInside = at + 1;
            break;
        }
    }
    ASSERT_GT(cutInside, 0u);

    for (size_t size : {size_t{0}, size_t{3}, cutInside, code.size() / 2, code.size() - 1}) {
        SCOPED_TRACE("truncated to " + std::to_string(size) + " of " + std::to_string(code.size()) +
                     " words");
        try {
            (void)checkShader("broken/truncated.frag", code.first(size));
            ADD_FAILURE() << "no vs::Error";
        } catch (const vs::Error& error) {
            EXPECT_TRUE(contains(error.what(), "broken/truncated.frag")) << error.what();
        }
    }
}

TEST(Dx9CheckerMalformed, BadMagicThrowsNamingTheShader) {
    std::span<const uint32_t> code = testShader("dx9_ok/gbuffer_mrt.frag").code;
    std::vector<uint32_t> words(code.begin(), code.end());
    words[0] = 0xDEADBEEFu;
    try {
        (void)checkShader("broken/magic.frag", words);
        ADD_FAILURE() << "no vs::Error";
    } catch (const vs::Error& error) {
        EXPECT_TRUE(contains(error.what(), "broken/magic.frag")) << error.what();
        EXPECT_TRUE(contains(error.what(), "malformed")) << error.what();
    }
}

TEST(Dx9CheckerTable, ListsEveryShaderWithItsInstructionCount) {
    std::vector<ShaderBinary> shaders = testShadersUnder(kOkFolder);
    shaders.push_back(testShader("dx9_violations/texel_fetch.frag"));
    shaders.push_back(testShader("dx9_violations/storage_image.frag"));
    std::vector<ShaderReport> reports = checkFragmentPath(shaders);
    std::string table = profileTable(reports);

    std::istringstream lines(table);
    std::string line;
    std::getline(lines, line);
    EXPECT_TRUE(contains(line, "instructions")) << table;
    for (const ShaderReport& report : reports) {
        ASSERT_TRUE(std::getline(lines, line)) << table;
        EXPECT_EQ(line.substr(0, report.shader.size()), report.shader) << table;
        EXPECT_TRUE(contains(line, " " + std::to_string(report.instructionCount) + " "))
            << "no instruction count " << report.instructionCount << " for " << report.shader
            << ":\n"
            << table;
        EXPECT_TRUE(contains(line, report.stage == ShaderStage::Vertex ? "vertex" : "fragment"))
            << line;
        if (report.ok()) {
            EXPECT_TRUE(line.ends_with(" ok")) << line;
        }
    }
    EXPECT_TRUE(contains(table, "1 violation: texel-fetch")) << table;
    EXPECT_TRUE(contains(table, "2 violations: image-read-write, storage-image")) << table;
}

/// Assembles SPIR-V text with SPIRV-Tools, for what glslang --target-env vulkan1.3 cannot
/// emit (SPIR-V 1.0 BufferBlock storage buffers, geometry shaders).
std::vector<uint32_t> assemble(std::string_view text) {
    spv_context context = spvContextCreate(SPV_ENV_VULKAN_1_0);
    spv_binary binary = nullptr;
    spv_diagnostic diagnostic = nullptr;
    spv_result_t result = spvTextToBinary(context, text.data(), text.size(), &binary, &diagnostic);
    std::string message = diagnostic && diagnostic->error ? diagnostic->error : "";
    spvDiagnosticDestroy(diagnostic);
    std::vector<uint32_t> words;
    if (result == SPV_SUCCESS) {
        words.assign(binary->code, binary->code + binary->wordCount);
    }
    spvBinaryDestroy(binary);
    spvContextDestroy(context);
    if (result != SPV_SUCCESS) {
        fail("test assembly failed: {}", message);
    }
    return words;
}

TEST(Dx9CheckerAssembled, UniformBufferBlockIsAStorageBuffer) {
    std::vector<uint32_t> words = assemble(R"(
               OpCapability Shader
               OpMemoryModel Logical GLSL450
               OpEntryPoint Fragment %main "main" %out
               OpExecutionMode %main OriginUpperLeft
               OpName %main "main"
               OpName %Samples "Samples"
               OpName %samples "samples"
               OpName %out "outColor"
               OpDecorate %Samples BufferBlock
               OpMemberDecorate %Samples 0 Offset 0
               OpDecorate %samples DescriptorSet 1
               OpDecorate %samples Binding 7
               OpDecorate %out Location 0
       %void = OpTypeVoid
         %fn = OpTypeFunction %void
      %float = OpTypeFloat 32
    %v4float = OpTypeVector %float 4
    %Samples = OpTypeStruct %v4float
%ptr_Samples = OpTypePointer Uniform %Samples
    %samples = OpVariable %ptr_Samples Uniform
        %int = OpTypeInt 32 1
      %int_0 = OpConstant %int 0
 %ptr_vec4_u = OpTypePointer Uniform %v4float
 %ptr_vec4_o = OpTypePointer Output %v4float
        %out = OpVariable %ptr_vec4_o Output
       %main = OpFunction %void None %fn
      %entry = OpLabel
          %p = OpAccessChain %ptr_vec4_u %samples %int_0
          %v = OpLoad %v4float %p
               OpStore %out %v
               OpReturn
               OpFunctionEnd
)");
    ShaderReport report = checkShader("assembled/buffer_block.frag", words);
    EXPECT_EQ(report.stage, ShaderStage::Fragment);
    expectViolations(report, {{"storage-buffer", {"set 1 binding 7", "'samples'", "BufferBlock"}}});
}

TEST(Dx9CheckerAssembled, GeometryStageIsRejected) {
    std::vector<uint32_t> words = assemble(R"(
               OpCapability Geometry
               OpMemoryModel Logical GLSL450
               OpEntryPoint Geometry %main "main"
               OpExecutionMode %main Triangles
               OpExecutionMode %main Invocations 1
               OpExecutionMode %main OutputTriangleStrip
               OpExecutionMode %main OutputVertices 3
       %void = OpTypeVoid
         %fn = OpTypeFunction %void
       %main = OpFunction %void None %fn
      %entry = OpLabel
               OpReturn
               OpFunctionEnd
)");
    ShaderReport report = checkShader("assembled/passthrough.geom", words);
    EXPECT_EQ(report.stage, ShaderStage::Compute);
    expectViolations(report, {{"stage", {"OpEntryPoint Geometry", "'main'"}},
                              {"capability", {"OpCapability Geometry"}}});
}

}  // namespace
}  // namespace vs::dx9
