#include "fg/detail/names.hpp"

#include <cstdint>
#include <utility>

#include <fmt/format.h>

namespace vs::fg::detail {
namespace {

template <typename Flags, size_t N>
std::string bitNames(Flags flags, const std::pair<Flags, const char*> (&table)[N]) {
    if (flags == 0) {
        return "none";
    }
    std::string out;
    auto append = [&out](const std::string& name) {
        if (!out.empty()) {
            out += '|';
        }
        out += name;
    };
    Flags rest = flags;
    for (const auto& [bits, name] : table) {
        if ((rest & bits) == bits) {
            append(name);
            rest &= ~bits;
        }
    }
    if (rest != 0) {
        append(fmt::format("{:#x}", static_cast<uint64_t>(rest)));
    }
    return out;
}

const std::pair<VkPipelineStageFlags2, const char*> kStages[] = {
    {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, "all-commands"},
    {VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT, "all-graphics"},
    {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, "transfer"},
    {VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, "top"},
    {VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, "indirect"},
    {VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT, "vertex-input"},
    {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, "vertex"},
    {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, "fragment"},
    {VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT, "early-tests"},
    {VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, "late-tests"},
    {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, "color-output"},
    {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, "compute"},
    {VK_PIPELINE_STAGE_2_COPY_BIT, "copy"},
    {VK_PIPELINE_STAGE_2_BLIT_BIT, "blit"},
    {VK_PIPELINE_STAGE_2_RESOLVE_BIT, "resolve"},
    {VK_PIPELINE_STAGE_2_CLEAR_BIT, "clear"},
    {VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, "bottom"},
    {VK_PIPELINE_STAGE_2_HOST_BIT, "host"},
};

const std::pair<VkAccessFlags2, const char*> kAccesses[] = {
    {VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, "sampled-read"},
    {VK_ACCESS_2_SHADER_STORAGE_READ_BIT, "storage-read"},
    {VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, "storage-write"},
    {VK_ACCESS_2_SHADER_READ_BIT, "shader-read"},
    {VK_ACCESS_2_SHADER_WRITE_BIT, "shader-write"},
    {VK_ACCESS_2_UNIFORM_READ_BIT, "uniform-read"},
    {VK_ACCESS_2_INPUT_ATTACHMENT_READ_BIT, "input-attachment-read"},
    {VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT, "color-read"},
    {VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, "color-write"},
    {VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, "depth-read"},
    {VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, "depth-write"},
    {VK_ACCESS_2_TRANSFER_READ_BIT, "transfer-read"},
    {VK_ACCESS_2_TRANSFER_WRITE_BIT, "transfer-write"},
    {VK_ACCESS_2_HOST_READ_BIT, "host-read"},
    {VK_ACCESS_2_HOST_WRITE_BIT, "host-write"},
    {VK_ACCESS_2_MEMORY_READ_BIT, "memory-read"},
    {VK_ACCESS_2_MEMORY_WRITE_BIT, "memory-write"},
};

const std::pair<VkImageUsageFlags, const char*> kUsages[] = {
    {VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "transfer-src"},
    {VK_IMAGE_USAGE_TRANSFER_DST_BIT, "transfer-dst"},
    {VK_IMAGE_USAGE_SAMPLED_BIT, "sampled"},
    {VK_IMAGE_USAGE_STORAGE_BIT, "storage"},
    {VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, "color-attachment"},
    {VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, "depth-attachment"},
    {VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT, "input-attachment"},
};

}  // namespace

std::string stageNames(VkPipelineStageFlags2 stages) {
    return bitNames(stages, kStages);
}
std::string accessNames(VkAccessFlags2 access) {
    return bitNames(access, kAccesses);
}
std::string usageNames(VkImageUsageFlags usage) {
    return bitNames(usage, kUsages);
}

std::string layoutName(VkImageLayout layout) {
    switch (layout) {
        case VK_IMAGE_LAYOUT_UNDEFINED:
            return "UNDEFINED";
        case VK_IMAGE_LAYOUT_GENERAL:
            return "GENERAL";
        case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL:
            return "COLOR_ATTACHMENT";
        case VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL:
            return "DEPTH_STENCIL_ATTACHMENT";
        case VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL:
            return "DEPTH_STENCIL_READ_ONLY";
        case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL:
            return "SHADER_READ_ONLY";
        case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL:
            return "TRANSFER_SRC";
        case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL:
            return "TRANSFER_DST";
        case VK_IMAGE_LAYOUT_PREINITIALIZED:
            return "PREINITIALIZED";
        case VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL:
            return "DEPTH_ATTACHMENT";
        case VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL:
            return "DEPTH_READ_ONLY";
        case VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL:
            return "READ_ONLY";
        case VK_IMAGE_LAYOUT_ATTACHMENT_OPTIMAL:
            return "ATTACHMENT";
        case VK_IMAGE_LAYOUT_PRESENT_SRC_KHR:
            return "PRESENT_SRC";
        default:
            return fmt::format("layout({})", static_cast<int>(layout));
    }
}

std::string formatName(VkFormat format) {
    switch (format) {
        case VK_FORMAT_UNDEFINED:
            return "UNDEFINED";
        case VK_FORMAT_R8_UNORM:
            return "R8_UNORM";
        case VK_FORMAT_R8_UINT:
            return "R8_UINT";
        case VK_FORMAT_R8G8B8A8_UNORM:
            return "R8G8B8A8_UNORM";
        case VK_FORMAT_R8G8B8A8_SRGB:
            return "R8G8B8A8_SRGB";
        case VK_FORMAT_B8G8R8A8_UNORM:
            return "B8G8R8A8_UNORM";
        case VK_FORMAT_B8G8R8A8_SRGB:
            return "B8G8R8A8_SRGB";
        case VK_FORMAT_R16_SFLOAT:
            return "R16_SFLOAT";
        case VK_FORMAT_R16G16_SFLOAT:
            return "R16G16_SFLOAT";
        case VK_FORMAT_R16G16B16A16_SFLOAT:
            return "R16G16B16A16_SFLOAT";
        case VK_FORMAT_R32_UINT:
            return "R32_UINT";
        case VK_FORMAT_R32_SFLOAT:
            return "R32_SFLOAT";
        case VK_FORMAT_R32G32_SFLOAT:
            return "R32G32_SFLOAT";
        case VK_FORMAT_R32G32B32A32_SFLOAT:
            return "R32G32B32A32_SFLOAT";
        case VK_FORMAT_D16_UNORM:
            return "D16_UNORM";
        case VK_FORMAT_X8_D24_UNORM_PACK32:
            return "X8_D24_UNORM_PACK32";
        case VK_FORMAT_D24_UNORM_S8_UINT:
            return "D24_UNORM_S8_UINT";
        case VK_FORMAT_D32_SFLOAT:
            return "D32_SFLOAT";
        case VK_FORMAT_D32_SFLOAT_S8_UINT:
            return "D32_SFLOAT_S8_UINT";
        default:
            return fmt::format("format({})", static_cast<int>(format));
    }
}

std::string descText(const ImageDesc& desc) {
    std::string out = fmt::format("{}x{} {}", desc.width, desc.height, formatName(desc.format));
    if (desc.mipLevels != 1) {
        out += fmt::format(" mips={}", desc.mipLevels);
    }
    if (desc.cube) {
        out += fmt::format(" cube layers={}", desc.layers);
    } else if (desc.layers != 1) {
        out += fmt::format(" layers={}", desc.layers);
    }
    return out;
}

std::string loadOpName(LoadOp load) {
    switch (load) {
        case LoadOp::DontCare:
            return "dont-care";
        case LoadOp::Clear:
            return "clear";
        case LoadOp::Load:
            return "load";
    }
    return "unknown";
}

}  // namespace vs::fg::detail
