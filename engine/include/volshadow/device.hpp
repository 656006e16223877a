#pragma once
// The host's Vulkan device, and what volshadow needs of it.
//
//     volshadow::DeviceRequirements needs = volshadow::deviceRequirements();
//     // add needs.extensions to VkDeviceCreateInfo::ppEnabledExtensionNames, chain a
//     // VkPhysicalDeviceVulkan13Features, then:
//     volshadow::enableRequiredFeatures(&features2);   // sets what volshadow needs to VK_TRUE
//     vkCreateDevice(...);

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

namespace volshadow {

struct DeviceRequirements {
    uint32_t apiVersion = 0;              ///< VK_API_VERSION_1_3
    std::vector<const char*> extensions;  ///< device extensions to enable
    /// Features to enable, e.g. "VkPhysicalDeviceVulkan13Features::dynamicRendering".
    std::vector<std::string> features;
};

DeviceRequirements deviceRequirements();

/// Sets every feature volshadow needs to VK_TRUE in a VkDeviceCreateInfo pNext chain (where
/// the chain holds a VkPhysicalDeviceVulkan13Features or the feature's own structure).
/// Throws volshadow::Error naming a feature no structure of the chain can hold.
void enableRequiredFeatures(void* deviceCreateInfoPNext);

/// The host's Vulkan objects; the host keeps owning every one of them.
struct HostDevice {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    /// The graphics + compute queue the host submits volshadow's commands on. volshadow
    /// records into the host's command buffers and never submits to it itself.
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    /// Used for every Vulkan object volshadow creates and destroys (null: the driver's).
    const VkAllocationCallbacks* allocator = nullptr;
    /// What the host enabled in vkCreateDevice: checked against deviceRequirements(), and a
    /// missing item is an error that names it.
    std::span<const char* const> enabledExtensions;
    const void* enabledFeatures = nullptr;  ///< VkDeviceCreateInfo::pNext
};

}  // namespace volshadow
