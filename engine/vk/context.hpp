#pragma once
// The Vulkan instance, device and queue volshadow renders with.
//
// By default the device is Mesa's lavapipe (the CPU rasteriser every CI machine has);
// ContextOptions::device, or the environment variable VOLSHADOW_DEVICE, picks another by
// index or by a substring of its name. With validation on, the Khronos validation layer runs
// with synchronization validation, and every message it sends is counted and kept: tests
// fail on any.

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

namespace vs::vk {

struct ContextOptions {
    bool validate = false;  ///< also turned on by the environment variable VOLSHADOW_VALIDATE=1
    std::string device;     ///< "" = lavapipe if present, else the first device; or index/name
};

/// Validation messages seen so far (thread-safe: the layer may call from any thread).
class ValidationLog {
public:
    void add(std::string message);
    size_t count() const;
    std::vector<std::string> messages() const;
    /// Forgets the messages seen so far (a test that provokes one on purpose).
    void clear();

private:
    mutable std::mutex mutex_;
    std::vector<std::string> messages_;
};

class Context {
public:
    explicit Context(const ContextOptions& options = {});
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    VkDriverId driverId() const { return driverId_; }
    bool validationEnabled() const { return validate_; }
    const ValidationLog& validationLog() const { return log_; }
    ValidationLog& validationLog() { return log_; }

    /// A memory type with `required` properties among `typeBits`; throws if none.
    uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const;

    /// Records commands with `record`, submits them and waits for the queue to finish.
    void submitAndWait(const std::function<void(VkCommandBuffer)>& record);

    /// vkCmdPushDescriptorSetKHR (an extension entry point, loaded at device creation).
    PFN_vkCmdPushDescriptorSetKHR cmdPushDescriptorSet = nullptr;

private:
    void createInstance();
    void pickPhysicalDevice(const std::string& wanted);
    void createDevice();
    void release();

    bool validate_ = false;
    ValidationLog log_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkDriverId driverId_{};
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    VkCommandPool commandPool_ = VK_NULL_HANDLE;
};

}  // namespace vs::vk
