#include "dx9/spirv_rules.hpp"

#include <spirv-tools/libspirv.h>
#include <spirv/unified1/GLSL.std.450.h>

namespace vs::dx9::rules {

namespace {

bool startsWith(std::string_view text, std::string_view prefix) {
    return text.substr(0, prefix.size()) == prefix;
}

}  // namespace

const Rule* ruleForOpcode(spv::Op opcode) {
    using spv::Op;
    switch (opcode) {
        case Op::OpImageRead:
        case Op::OpImageWrite:
        case Op::OpImageTexelPointer:
        case Op::OpImageSparseRead:
            return &kImageReadWrite;
        case Op::OpImageFetch:
        case Op::OpImageSparseFetch:
        case Op::OpFragmentFetchAMD:
        case Op::OpFragmentMaskFetchAMD:
            return &kTexelFetch;
        case Op::OpImageQuerySize:
        case Op::OpImageQuerySizeLod:
        case Op::OpImageQueryLevels:
        case Op::OpImageQuerySamples:
        case Op::OpImageQueryLod:
        case Op::OpImageQueryFormat:
        case Op::OpImageQueryOrder:
            return &kImageQuery;
        case Op::OpImageGather:
        case Op::OpImageDrefGather:
        case Op::OpImageSparseGather:
        case Op::OpImageSparseDrefGather:
            return &kGather;
        case Op::OpBitwiseAnd:
        case Op::OpBitwiseOr:
        case Op::OpBitwiseXor:
        case Op::OpNot:
        case Op::OpShiftLeftLogical:
        case Op::OpShiftRightLogical:
        case Op::OpShiftRightArithmetic:
        case Op::OpBitCount:
        case Op::OpBitReverse:
        case Op::OpBitFieldInsert:
        case Op::OpBitFieldSExtract:
        case Op::OpBitFieldUExtract:
            return &kBitwise;
        case Op::OpDemoteToHelperInvocation:
        case Op::OpIsHelperInvocationEXT:
            return &kDemote;
        default:
            break;
    }
    // Atomics and subgroup/group operations are open families that grow with every vendor
    // extension, so they are recognised by their grammar name (SPIRV-Tools' opcode table),
    // not by a list that would silently miss the next one.
    std::string_view name = spvOpcodeString(static_cast<uint32_t>(opcode));
    if (startsWith(name, "Atomic")) {
        return &kAtomic;
    }
    // OpGroupDecorate and OpGroupMemberDecorate are decoration groups, not group operations.
    if (startsWith(name, "GroupNonUniform") || startsWith(name, "Subgroup") ||
        (startsWith(name, "Group") && !startsWith(name, "GroupDecorate") &&
         !startsWith(name, "GroupMemberDecorate"))) {
        return &kSubgroup;
    }
    return nullptr;
}

bool isBitManipulationExtInst(uint32_t glslStd450Instruction) {
    switch (static_cast<GLSLstd450>(glslStd450Instruction)) {
        case GLSLstd450FindILsb:
        case GLSLstd450FindSMsb:
        case GLSLstd450FindUMsb:
        case GLSLstd450PackSnorm4x8:
        case GLSLstd450PackUnorm4x8:
        case GLSLstd450PackSnorm2x16:
        case GLSLstd450PackUnorm2x16:
        case GLSLstd450PackHalf2x16:
        case GLSLstd450PackDouble2x32:
        case GLSLstd450UnpackSnorm2x16:
        case GLSLstd450UnpackUnorm2x16:
        case GLSLstd450UnpackHalf2x16:
        case GLSLstd450UnpackSnorm4x8:
        case GLSLstd450UnpackUnorm4x8:
        case GLSLstd450UnpackDouble2x32:
            return true;
        default:
            return false;
    }
}

bool isCapabilityAllowed(spv::Capability capability) {
    // A whitelist, because every capability glslang adds beyond these unlocks something SM3
    // lacks (Int64, Float64, StorageImage*, ImageQuery, SampledBuffer, InputAttachment,
    // GroupNonUniform*, SampledCubeArray, MinLod, ClipDistance, ...). Image1D is the storage
    // side of 1D images; Sampled1D is plain 1D textures, which DX9 has. DerivativeControl
    // (dFdxFine/Coarse) is kept: SM3 has ddx/ddy, and fine/coarse only pin their precision.
    switch (capability) {
        case spv::Capability::Shader:
        case spv::Capability::Matrix:
        case spv::Capability::Sampled1D:
        case spv::Capability::DerivativeControl:
            return true;
        default:
            return false;
    }
}

bool isExtensionAllowed(std::string_view extension) {
    // Non-semantic info only carries debug information; terminate_invocation is how older
    // SPIR-V versions spell discard.
    return extension == "SPV_KHR_non_semantic_info" || extension == "SPV_KHR_terminate_invocation";
}

bool isExtInstSetAllowed(std::string_view set) {
    return set == "GLSL.std.450" || startsWith(set, "NonSemantic.");
}

}  // namespace vs::dx9::rules
