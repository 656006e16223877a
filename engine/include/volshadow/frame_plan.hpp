#pragma once
// The passes of one frame as plain descriptions, for a host that schedules them in its own
// frame graph (way (a) of docs/integration.md): the images they use, each pass's reads and
// writes with stage, access and layout, and a function that records the pass.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

#include "volshadow/types.hpp"

namespace volshadow {

/// An image the host binds: the image and a view of it (a depth-aspect view for depth
/// formats). The layouts they are in are part of FrameInputs.
struct ImageBinding {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;  ///< the whole image
    /// An image of several layers or mip levels (a point light's six-layer shadow map): a 2D
    /// view of each, index level * layers + layer, with the aspect of `view`. volshadow reads
    /// layers one at a time, as DX9-class hardware can (texture arrays are Direct3D 10); a
    /// host's shadow pass has these views already as its attachments.
    std::vector<VkImageView> subresourceViews;
};

enum class ResourceRole {
    Input,         ///< the host's: depth, shadow map, projector texture
    Output,        ///< the host's: scatter and transmittance images, or its colour target
    Intermediate,  ///< volshadow's, allocated by the host's graph for the frame (may alias)
    /// volshadow's own image, kept across frames (a frame slot's tables, its shadow map in
    /// volshadow's layout): ResourceDescription::image names it for the host's barriers, and
    /// its binding is ignored.
    Persistent,
};

/// The state of an image at a point of the frame: its layout and the last stage and access
/// that touched it (stage NONE with layout UNDEFINED: its content is discarded).
struct ImageState {
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

struct ResourceDescription {
    std::string name;  ///< e.g. "depth", "minmax-tree"
    ResourceRole role = ResourceRole::Intermediate;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t layers = 1;
    uint32_t mipLevels = 1;
    bool cube = false;
    VkImageUsageFlags usage = 0;     ///< the union of every declared use (intermediates)
    VkImage image = VK_NULL_HANDLE;  ///< ResourceRole::Persistent only
    /// Inputs, outputs and persistent images: the state before the first pass, and the one
    /// the host's graph must leave them in after the last (a persistent image's next frame
    /// starts from it). Intermediates start UNDEFINED and end as the host likes.
    ImageState initial;
    ImageState final;
};

/// One use of a resource by a pass. Before the pass, the resource must be in `layout` with
/// the writes of earlier passes made visible to `stage`/`access`; the host's graph places
/// those barriers. A pass records none between passes.
struct ResourceUse {
    uint32_t resource = 0;  ///< index into FramePlan::resources
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool write = false;
};

struct PassDescription {
    std::string name;
    PassForm form = PassForm::Fragment;
    std::vector<ResourceUse> uses;
    /// Records the pass (dynamic rendering included for fragment passes) into `commandBuffer`,
    /// with `bindings[i]` the image bound to resource i. Valid until the next update() of
    /// the same frame slot.
    std::function<void(VkCommandBuffer commandBuffer, std::span<const ImageBinding> bindings)>
        record;
};

struct FramePlan {
    std::vector<ResourceDescription> resources;
    std::vector<PassDescription> passes;  ///< in an order that satisfies every dependency
};

}  // namespace volshadow
