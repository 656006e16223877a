#pragma once
// The engine's Vulkan instance and device. The device enables exactly what volshadow asks
// for (volshadow::deviceRequirements, volshadow::enableRequiredFeatures): the engine's own
// passes need dynamic rendering and synchronization2, which that list holds too.

#include <atomic>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

#include "volshadow/device.hpp"

namespace host {

class VulkanDevice {
public:
    /// `validate`: the Khronos validation layer with synchronization validation; every
    /// warning or error it reports is counted (validationMessages()).
    /// `wanted`: a device name substring; empty picks lavapipe if present, else the first
    /// device that has what volshadow needs.
    VulkanDevice(bool validate, const std::string& wanted);
    ~VulkanDevice();
    VulkanDevice(const VulkanDevice&) = delete;
    VulkanDevice& operator=(const VulkanDevice&) = delete;

    /// What volshadow::Volumetrics::create needs to know about this device.
    volshadow::HostDevice hostDevice() const;

    VkDevice device() const { return device_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const std::string& name() const { return name_; }
    size_t validationMessages() const { return messages_.load(); }

private:
    void createInstance(bool validate);
    void pickPhysicalDevice(const std::string& wanted);
    void createDevice();
    void release();

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    std::string name_;
    std::atomic<size_t> messages_{0};
    // Kept for hostDevice(): what vkCreateDevice was given.
    volshadow::DeviceRequirements requirements_;
    VkPhysicalDeviceVulkan13Features features13_{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
};

}  // namespace host
