#include "vk/device_requirements.hpp"

#include <array>
#include <cstring>

#include "core/error.hpp"

namespace vs::vk {

namespace {

constexpr std::array<const char*, 1> kExtensions{VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};

VkBool32* member(VkBaseOutStructure* structure, size_t offset) {
    return reinterpret_cast<VkBool32*>(reinterpret_cast<std::byte*>(structure) + offset);
}

const VkBool32* member(const VkBaseInStructure* structure, size_t offset) {
    return reinterpret_cast<const VkBool32*>(reinterpret_cast<const std::byte*>(structure) +
                                             offset);
}

std::string versionText(uint32_t version) {
    return fmt::format("{}.{}", VK_API_VERSION_MAJOR(version), VK_API_VERSION_MINOR(version));
}

}  // namespace

std::span<const char* const> requiredDeviceExtensions() {
    return kExtensions;
}

const std::vector<RequiredFeature>& requiredFeatures() {
    static const std::vector<RequiredFeature> features{
        {"VkPhysicalDeviceVulkan13Features::dynamicRendering",
         {{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
           offsetof(VkPhysicalDeviceVulkan13Features, dynamicRendering)},
          {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES,
           offsetof(VkPhysicalDeviceDynamicRenderingFeatures, dynamicRendering)}}},
        {"VkPhysicalDeviceVulkan13Features::synchronization2",
         {{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
           offsetof(VkPhysicalDeviceVulkan13Features, synchronization2)},
          {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES,
           offsetof(VkPhysicalDeviceSynchronization2Features, synchronization2)}}},
        // glslang 12 emits LocalSizeId for compute shaders under vulkan1.3 (notes/platform.md).
        {"VkPhysicalDeviceVulkan13Features::maintenance4",
         {{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
           offsetof(VkPhysicalDeviceVulkan13Features, maintenance4)},
          {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_FEATURES,
           offsetof(VkPhysicalDeviceMaintenance4Features, maintenance4)}}},
    };
    return features;
}

RequiredFeatureChain::RequiredFeatureChain() {
    features.pNext = &v13;
    enableRequiredFeatures(&features);
}

void enableRequiredFeatures(void* chain) {
    for (const RequiredFeature& feature : requiredFeatures()) {
        bool placed = false;
        for (auto* s = static_cast<VkBaseOutStructure*>(chain); s != nullptr && !placed;
             s = s->pNext) {
            for (const FeatureLocation& location : feature.locations) {
                if (s->sType == location.structure) {
                    *member(s, location.offset) = VK_TRUE;
                    placed = true;
                    break;
                }
            }
        }
        if (!placed) {
            fail(
                "enableRequiredFeatures: the device-creation chain holds no structure for {} "
                "(chain a VkPhysicalDeviceVulkan13Features)",
                feature.name);
        }
    }
}

void checkDevice(VkPhysicalDevice physicalDevice, const EnabledDeviceState& enabled) {
    VkPhysicalDeviceProperties properties{};
    vkGetPhysicalDeviceProperties(physicalDevice, &properties);
    if (properties.apiVersion < kRequiredApiVersion) {
        fail("device '{}' supports Vulkan {}; volshadow needs {}", properties.deviceName,
             versionText(properties.apiVersion), versionText(kRequiredApiVersion));
    }
    for (const char* extension : requiredDeviceExtensions()) {
        bool on = false;
        for (const char* name : enabled.extensions) {
            on = on || (name != nullptr && std::strcmp(name, extension) == 0);
        }
        if (!on) {
            fail(
                "device extension {} is not enabled on the host's device (enable every name "
                "of volshadow::deviceRequirements().extensions in vkCreateDevice)",
                extension);
        }
    }
    for (const RequiredFeature& feature : requiredFeatures()) {
        bool on = false;
        for (auto* s = static_cast<const VkBaseInStructure*>(enabled.featureChain); s != nullptr;
             s = s->pNext) {
            for (const FeatureLocation& location : feature.locations) {
                on = on || (s->sType == location.structure && *member(s, location.offset));
            }
        }
        if (!on) {
            fail(
                "device feature {} is not enabled on the host's device (pass the "
                "VkDeviceCreateInfo pNext chain through volshadow::enableRequiredFeatures)",
                feature.name);
        }
    }
}

}  // namespace vs::vk
