#pragma once
// The rules of the DX9 profile as the SPIR-V checker states them, and the tables that map
// SPIR-V opcodes, capabilities and extensions onto them. Internal to engine/dx9.

#include <cstdint>
#include <string_view>

#include <spirv/unified1/spirv.hpp11>

namespace vs::dx9::rules {

struct Rule {
    std::string_view id;  ///< short and stable: tests and log searches match on it
    /// What dx9-profile.md says, so that a failure explains itself. No final full stop:
    /// ShaderReport::describe() follows it with ": <detail>".
    std::string_view sentence;
};

inline constexpr Rule kStage{
    "stage",
    "Stages: vertex and fragment only; no compute, geometry, tessellation, mesh or "
    "ray-tracing stages"};
inline constexpr Rule kStorageBuffer{
    "storage-buffer",
    "Descriptor types: no storage buffers; reads are sampled textures and uniform data "
    "(uniform buffers, push constants)"};
inline constexpr Rule kStorageImage{
    "storage-image",
    "Descriptor types: no storage images; writes are colour attachments and depth only"};
inline constexpr Rule kTexelBuffer{
    "texel-buffer", "Descriptor types: no texel buffers; keep tables in textures and sample them"};
inline constexpr Rule kInputAttachment{
    "input-attachment",
    "Descriptor types: no input attachments; sample the earlier target as a texture"};
inline constexpr Rule kDescriptorType{
    "descriptor-type",
    "Reads: sampled textures (combined image samplers or sampled image + sampler) and uniform "
    "data only"};
inline constexpr Rule kStorageClass{
    "storage-class",
    "Reads: sampled textures and uniform data; writes: colour attachments and depth only (no "
    "workgroup, physical or other memory)"};
inline constexpr Rule kIntegerFormat{
    "integer-format",
    "Formats: RGBA8, R16F, RG16F, RGBA16F, R32F, RG32F, RGBA32F; no integer formats (no "
    "integer textures or integer colour outputs)"};
inline constexpr Rule kTextureCount{
    "texture-count", "At most 16 textures bound to one fragment shader, 4 to a vertex shader"};
inline constexpr Rule kColorOutputs{
    "color-outputs", "Writes: colour attachments only, at most 4 at once (the DX9 MRT limit)"};
inline constexpr Rule kFragmentWrites{
    "fragment-writes",
    "Writes: colour attachments and the depth attachment only (gl_FragDepth is the one "
    "built-in output)"};
inline constexpr Rule kImageReadWrite{
    "image-read-write",
    "Instructions: no image read/write (OpImageRead, OpImageWrite, OpImageTexelPointer)"};
inline constexpr Rule kAtomic{"atomic", "Instructions: no atomics (OpAtomic*)"};
inline constexpr Rule kTexelFetch{
    "texel-fetch",
    "Instructions: no integer-addressed texel loads (OpImageFetch, i.e. texelFetch); sample at "
    "texel centres with textureLod"};
inline constexpr Rule kImageQuery{
    "image-query",
    "Instructions: no size queries (OpImageQuerySize*, i.e. textureSize, and the other image "
    "queries); pass sizes as uniforms"};
inline constexpr Rule kBitwise{
    "bitwise",
    "Instructions: no bitwise and shift operations (OpBitwise*, OpShift*, OpBitCount, "
    "OpBitReverse, OpBitFieldExtract/Insert, bit reinterpretation and packing); SM3 has no "
    "integer ALU beyond loop counters"};
inline constexpr Rule kSubgroup{"subgroup", "Instructions: no subgroup operations"};
inline constexpr Rule kDemote{
    "demote",
    "Instructions: no demote-to-helper extension and no helper-invocation queries; discard "
    "(SM3 texkill) is allowed"};
inline constexpr Rule k64Bit{"64-bit", "Instructions: no 64-bit types"};
inline constexpr Rule kCapability{
    "capability",
    "Capabilities: nothing beyond Shader and the image/sampling basics (allowed: Shader, "
    "Matrix, Sampled1D, DerivativeControl)"};
inline constexpr Rule kExtension{
    "extension",
    "Capabilities: nothing beyond Shader and the image/sampling basics, so no SPIR-V "
    "extension or instruction set beyond GLSL.std.450 and non-semantic debug sets"};
inline constexpr Rule kGather{
    "gather",
    "Reads: textures are sampled with normalised coordinates (tex2D, tex2Dlod); textureGather "
    "(OpImage*Gather) is Shader Model 4.1"};
inline constexpr Rule kTextureType{
    "texture-type",
    "Reads: sampled textures of the kinds DX9 has (1D, 2D, 3D, cube, shadow); texture arrays "
    "and multisampled textures are Direct3D 10"};
inline constexpr Rule kTexelOffset{
    "texel-offset",
    "Reads: textures are addressed with normalised coordinates; integer texel offsets "
    "(Offset/ConstOffset operands, i.e. textureOffset) are Shader Model 4: add the offset to "
    "the coordinate"};

/// The rule an instruction breaks by its opcode alone, or nullptr. Opcodes whose verdict
/// depends on operands (OpBitcast, OpExtInst, image operands) are the checker's business.
const Rule* ruleForOpcode(spv::Op opcode);

/// Whether a GLSL.std.450 extended instruction is integer bit manipulation (findLSB/findMSB,
/// pack/unpack), which SM3 cannot do either.
bool isBitManipulationExtInst(uint32_t glslStd450Instruction);

bool isCapabilityAllowed(spv::Capability capability);
bool isExtensionAllowed(std::string_view extension);
bool isExtInstSetAllowed(std::string_view set);

}  // namespace vs::dx9::rules
