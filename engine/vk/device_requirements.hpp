#pragma once
// What volshadow needs of a Vulkan device, in one table: the API version, the device
// extensions and the features. volshadow's own context enables exactly these; a host engine
// that hands in its own device is checked against them, feature by feature, so that a missing
// one is an error naming it rather than a validation message or a crash later.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

namespace vs::vk {

inline constexpr uint32_t kRequiredApiVersion = VK_API_VERSION_1_3;

/// Where a feature's VkBool32 can be enabled: a structure of the VkDeviceCreateInfo pNext
/// chain and the member's offset in it. A feature promoted to core has several places (the
/// VkPhysicalDeviceVulkan13Features member and its original extension structure).
struct FeatureLocation {
    VkStructureType structure;
    size_t offset;
};

struct RequiredFeature {
    const char* name;  ///< e.g. "VkPhysicalDeviceVulkan13Features::dynamicRendering"
    std::vector<FeatureLocation> locations;  ///< the first is the one volshadow itself uses
};

std::span<const char* const> requiredDeviceExtensions();
const std::vector<RequiredFeature>& requiredFeatures();

/// The feature structures volshadow's own device enables, linked: features.pNext -> v13.
struct RequiredFeatureChain {
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};

    RequiredFeatureChain();
    RequiredFeatureChain(const RequiredFeatureChain&) = delete;
    RequiredFeatureChain& operator=(const RequiredFeatureChain&) = delete;
};

/// Sets every required feature to VK_TRUE in `chain`, a VkDeviceCreateInfo pNext chain (a
/// host's). Throws vs::Error naming a required feature none of whose structures is in it.
void enableRequiredFeatures(void* chain);

/// What a host enabled when it created its device.
struct EnabledDeviceState {
    std::span<const char* const> extensions;  ///< VkDeviceCreateInfo::ppEnabledExtensionNames
    const void* featureChain = nullptr;       ///< VkDeviceCreateInfo::pNext
};

/// Checks the device against the table: API version, extensions the device supports and the
/// host enabled, features enabled in the chain. Throws vs::Error naming each missing item.
void checkDevice(VkPhysicalDevice physicalDevice, const EnabledDeviceState& enabled);

}  // namespace vs::vk
