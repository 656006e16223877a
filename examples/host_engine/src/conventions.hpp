#pragma once
// The engine's own conventions, which volshadow is told about, not the other way round:
//   camera:     reversed Z with the far plane at infinity, D32_SFLOAT, cleared to 0;
//               a Vulkan-style projection (clip y points down the image).
//   shadow map: standard Z (near 0, far 1), D16_UNORM, cleared to 1; a spot light's map is
//               a perspective over its outer cone, a point light's six layers are the faces
//               of a cube in Vulkan's face order and orientation.
//   radiance:   RGBA16F for its own surfaces, RGBA32F for volshadow's two images.

#include <array>
#include <cstdint>

#include <vulkan/vulkan_core.h>
#include <glm/glm.hpp>

#include "scene.hpp"

namespace host {

/// The surface pass's radiance (the engine's HDR target).
inline constexpr VkFormat kSurfaceFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
/// volshadow's scatter and transmittance images: 32-bit float, so that the EXR files carry
/// volshadow's values unrounded (RGBA16F works as well; its rounding, about 2^-12 relative,
/// would then be most of the difference to `volshadow render`).
inline constexpr VkFormat kVolumetricsFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
inline constexpr VkFormat kCameraDepthFormat = VK_FORMAT_D32_SFLOAT;
inline constexpr float kCameraDepthClear = 0.0f;  // reversed: far is 0
inline constexpr VkCompareOp kCameraDepthTest = VK_COMPARE_OP_GREATER_OR_EQUAL;
inline constexpr VkFormat kShadowFormat = VK_FORMAT_D16_UNORM;
inline constexpr float kShadowClear = 1.0f;
inline constexpr VkCompareOp kShadowDepthTest = VK_COMPARE_OP_LESS_OR_EQUAL;

/// World to view of a camera looking down its -Z: the inverse of its node's transform.
glm::dmat4 viewOf(const glm::dmat4& cameraToWorld);

/// Reversed-Z, infinite-far perspective in Vulkan clip space.
glm::dmat4 reversedInfiniteProjection(double yfov, double aspect, double znear);

/// The shadow map's layers, world to Vulkan clip space (standard Z).
struct ShadowViews {
    uint32_t layers = 1;
    std::array<glm::dmat4, 6> viewProjection{};
};

ShadowViews shadowViews(const Scene& scene);

}  // namespace host
