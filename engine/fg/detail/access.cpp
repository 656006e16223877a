#include "fg/detail/access.hpp"

namespace vs::fg {

namespace detail {

VkImageUsageFlags usageOf(const Access& use) {
    VkImageUsageFlags usage = 0;
    if ((use.access & VK_ACCESS_2_SHADER_SAMPLED_READ_BIT) != 0 ||
        use.layout == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL ||
        use.layout == VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL ||
        use.layout == VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL) {
        usage |= VK_IMAGE_USAGE_SAMPLED_BIT;
    }
    if ((use.access &
         (VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT)) != 0) {
        usage |= VK_IMAGE_USAGE_STORAGE_BIT;
    }
    // The legacy combined bits say "some shader access": GENERAL means storage, any other
    // layout means sampling.
    if ((use.access & (VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT)) != 0) {
        usage |= use.layout == VK_IMAGE_LAYOUT_GENERAL ||
                         (use.access & VK_ACCESS_2_SHADER_WRITE_BIT) != 0
                     ? VK_IMAGE_USAGE_STORAGE_BIT
                     : VK_IMAGE_USAGE_SAMPLED_BIT;
    }
    if ((use.access &
         (VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT)) != 0 ||
        use.layout == VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL) {
        usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    }
    if ((use.access & (VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT)) != 0 ||
        use.layout == VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL ||
        use.layout == VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL) {
        usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    }
    if ((use.access & VK_ACCESS_2_TRANSFER_READ_BIT) != 0 ||
        use.layout == VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL) {
        usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    }
    if ((use.access & VK_ACCESS_2_TRANSFER_WRITE_BIT) != 0 ||
        use.layout == VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL) {
        usage |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    }
    return usage;
}

}  // namespace detail
}  // namespace vs::fg
