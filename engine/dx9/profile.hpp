#pragma once
// The DX9-class (Shader Model 3.0) limits of the fragment path, in one place, shared by the
// frame graph (which refuses fragment-form passes that break them) and the SPIR-V checker.
// See ../shared/design/dx9-profile.md and docs/architecture.md.

#include <cstdint>

#include <vulkan/vulkan_core.h>

namespace vs::dx9 {

inline constexpr uint32_t kMaxImageSide = 4096;
inline constexpr uint32_t kMaxColorAttachments = 4;
inline constexpr uint32_t kMaxFragmentTextures = 16;
inline constexpr uint32_t kMaxVertexTextures = 4;

/// Render-target and texture formats a DX9-class part has: RGBA8 (either byte order: BGRA is
/// D3DFMT_A8R8G8B8, the back buffer's, which a swapchain image has), 16/32-bit float with 1, 2
/// or 4 channels. Depth formats are allowed for depth attachments only.
inline bool isColorFormatAllowed(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R8G8B8A8_UNORM:
        case VK_FORMAT_R8G8B8A8_SRGB:
        case VK_FORMAT_B8G8R8A8_UNORM:
        case VK_FORMAT_B8G8R8A8_SRGB:
        case VK_FORMAT_R16_SFLOAT:
        case VK_FORMAT_R16G16_SFLOAT:
        case VK_FORMAT_R16G16B16A16_SFLOAT:
        case VK_FORMAT_R32_SFLOAT:
        case VK_FORMAT_R32G32_SFLOAT:
        case VK_FORMAT_R32G32B32A32_SFLOAT:
            return true;
        default:
            return false;
    }
}

inline bool isDepthFormat(VkFormat format) {
    return format == VK_FORMAT_D16_UNORM || format == VK_FORMAT_D32_SFLOAT ||
           format == VK_FORMAT_X8_D24_UNORM_PACK32 || format == VK_FORMAT_D24_UNORM_S8_UINT ||
           format == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

}  // namespace vs::dx9
