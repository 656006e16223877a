#pragma once
// The vocabulary of device images that the Vulkan layer and the frame graph share: what an
// image is (ImageDesc), how a pass uses it (Access: stage, access bits, layout) and the
// Vulkan objects behind it (PhysicalImage). Types only: nothing here needs a device.

#include <cstdint>
#include <vector>

#include <vulkan/vulkan_core.h>

namespace vs::vk {

struct ImageDesc {
    uint32_t width = 1;
    uint32_t height = 1;
    VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
    uint32_t mipLevels = 1;
    uint32_t layers = 1;  ///< 6 with `cube` for a cube map
    bool cube = false;

    bool operator==(const ImageDesc&) const = default;
};

/// One use of an image by a pass: the pipeline stages that touch it, how, and in which layout.
struct Access {
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    const char* name = "none";  ///< short label used in dumps, e.g. "sampled-fragment"

    bool writes() const;
    bool operator==(const Access& other) const {
        return stage == other.stage && access == other.access && layout == other.layout;
    }
};

/// The accesses passes normally need. Any other Access works too.
namespace access {
extern const Access kNone;             ///< nothing yet (an image whose content is undefined)
extern const Access kSampledFragment;  ///< textureLod in a fragment shader
extern const Access kSampledVertex;    ///< textureLod in a vertex shader
extern const Access kSampledCompute;   ///< texture sampling in a compute shader
extern const Access kColorAttachment;  ///< render target of a fragment pass
extern const Access kDepthAttachment;  ///< depth test and write of a raster pass
extern const Access kStorageWriteCompute;
extern const Access kStorageReadCompute;
extern const Access kTransferSrc;
extern const Access kTransferDst;
}  // namespace access

/// Every access bit that writes memory.
inline constexpr VkAccessFlags2 kWriteAccessMask =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT |
    VK_ACCESS_2_VIDEO_DECODE_WRITE_BIT_KHR | VK_ACCESS_2_TRANSFORM_FEEDBACK_WRITE_BIT_EXT |
    VK_ACCESS_2_TRANSFORM_FEEDBACK_COUNTER_WRITE_BIT_EXT |
    VK_ACCESS_2_COMMAND_PREPROCESS_WRITE_BIT_NV | VK_ACCESS_2_ACCELERATION_STRUCTURE_WRITE_BIT_KHR |
    VK_ACCESS_2_MICROMAP_WRITE_BIT_EXT | VK_ACCESS_2_OPTICAL_FLOW_WRITE_BIT_NV;

/// The Vulkan objects behind one image, as the backend provides them.
struct PhysicalImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;  ///< whole image (all levels and layers)
    ImageDesc desc;
    /// 2D views of single subresources, index level * layers + layer (for rendering into a
    /// mip level or a cube face); empty when the image has one level and one layer.
    std::vector<VkImageView> subresourceViews;
    VkImageView subresourceView(uint32_t level, uint32_t layer) const {
        return subresourceViews.empty() ? view : subresourceViews[level * desc.layers + layer];
    }
};

}  // namespace vs::vk
