#pragma once
// The Vulkan instance, device and queue volshadow renders with: its own (volshadow's tools and
// tests), or a host engine's (HostDevice), of which it creates and destroys nothing.
//
// By default the device is Mesa's lavapipe (the CPU rasteriser every CI machine has);
// ContextOptions::device, or the environment variable VOLSHADOW_DEVICE, picks another by
// index or by a substring of its name. With validation on, the Khronos validation layer runs
// with synchronization validation, and every message it sends is counted and kept: tests
// fail on any.

#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

namespace vs::vk {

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

struct ContextOptions {
    bool validate = false;  ///< also turned on by the environment variable VOLSHADOW_VALIDATE=1
    std::string device;     ///< "" = lavapipe if present, else the first device; or index/name
    /// Where validation messages go, when set; else into the context's own log. A log that
    /// outlives the context also holds what the layer reports while the context is destroyed
    /// (objects never destroyed), which the context's own log cannot be read for.
    ValidationLog* log = nullptr;
    /// Enabled besides volshadow's own: a windowed tool's surface extensions (instance) and
    /// VK_KHR_swapchain (device).
    std::vector<const char*> instanceExtensions;
    std::vector<const char*> deviceExtensions;
};

/// A host engine's Vulkan objects. The host keeps owning them; `enabled` is what it enabled at
/// vkCreateDevice, checked against vk/device_requirements.hpp.
struct HostDevice {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE;  ///< graphics + compute; volshadow's frames never submit
    uint32_t queueFamily = 0;
    const VkAllocationCallbacks* allocator = nullptr;  ///< used for every object volshadow makes
    std::span<const char* const> enabledExtensions;
    const void* enabledFeatures = nullptr;  ///< VkDeviceCreateInfo::pNext
};

class Context {
public:
    explicit Context(const ContextOptions& options = {});
    /// Adopts a host's device after checking it has what volshadow needs (throws vs::Error
    /// naming what is missing). Validation, if any, is the host's.
    explicit Context(const HostDevice& host);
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
    /// Whether the instance and device are the host's (HostDevice) rather than volshadow's.
    bool hostOwned() const { return hostOwned_; }
    /// The device extensions enabled at vkCreateDevice (volshadow's own device).
    std::span<const char* const> enabledDeviceExtensions() const { return deviceExtensions_; }
    /// Host allocation callbacks for every object created on this device (null: the driver's).
    const VkAllocationCallbacks* allocator() const { return allocator_; }
    const ValidationLog& validationLog() const { return *log_; }
    ValidationLog& validationLog() { return *log_; }

    /// A memory type with `required` properties among `typeBits`; throws if none.
    uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const;

    /// Records commands with `record`, submits them and waits for the queue to finish. The
    /// tools' readbacks and one-off uploads use it; no per-frame path of the library does.
    void submitAndWait(const std::function<void(VkCommandBuffer)>& record);
    /// Submits `cmd` (what was recorded so far), waits for the queue, and returns a new command
    /// buffer to go on recording in.
    using CutFn = std::function<VkCommandBuffer(VkCommandBuffer cmd)>;
    /// submitAndWait in parts: `record` may cut the recording where it likes (the per-pass
    /// wall clock of fg::runGraph). The last part is submitted when `record` returns.
    void submitAndWaitInParts(const std::function<void(VkCommandBuffer, const CutFn&)>& record);
    /// The submissions submitAndWait and submitAndWaitInParts have made so far.
    uint64_t submissions() const { return submissions_; }

    /// vkCmdPushDescriptorSetKHR (an extension entry point, loaded at device creation).
    PFN_vkCmdPushDescriptorSetKHR cmdPushDescriptorSet = nullptr;

private:
    void createInstance(const std::vector<const char*>& extraExtensions);
    void pickPhysicalDevice(const std::string& wanted);
    void createDevice(const std::vector<const char*>& extraExtensions);
    void loadDeviceFunctions();
    void release();

    bool validate_ = false;
    bool hostOwned_ = false;
    const VkAllocationCallbacks* allocator_ = nullptr;
    ValidationLog ownLog_;
    ValidationLog* log_ = &ownLog_;  ///< ContextOptions::log or ownLog_
    std::vector<const char*> deviceExtensions_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkDriverId driverId_{};
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    VkCommandPool commandPool_ = VK_NULL_HANDLE;
    uint64_t submissions_ = 0;
};

}  // namespace vs::vk
