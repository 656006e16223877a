#include "vulkan_device.hpp"

#include <cstdio>
#include <cstring>

#include "check.hpp"

namespace host {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL countMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                            VkDebugUtilsMessageTypeFlagsEXT,
                                            const VkDebugUtilsMessengerCallbackDataEXT* data,
                                            void* user) {
    std::fprintf(stderr, "validation: [%s] %s\n", data->pMessageIdName ? data->pMessageIdName : "",
                 data->pMessage ? data->pMessage : "");
    ++*static_cast<std::atomic<size_t>*>(user);
    return VK_FALSE;
}

bool hasLayer(const char* name) {
    uint32_t count = 0;
    HOST_VK(vkEnumerateInstanceLayerProperties(&count, nullptr));
    std::vector<VkLayerProperties> layers(count);
    HOST_VK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
    for (const VkLayerProperties& layer : layers) {
        if (std::strcmp(layer.layerName, name) == 0) {
            return true;
        }
    }
    return false;
}

bool hasExtensions(VkPhysicalDevice device, const std::vector<const char*>& wanted) {
    uint32_t count = 0;
    HOST_VK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr));
    std::vector<VkExtensionProperties> present(count);
    HOST_VK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, present.data()));
    for (const char* name : wanted) {
        bool found = false;
        for (const VkExtensionProperties& p : present) {
            found = found || std::strcmp(p.extensionName, name) == 0;
        }
        if (!found) {
            return false;
        }
    }
    return true;
}

}  // namespace

VulkanDevice::VulkanDevice(bool validate, const std::string& wanted)
    : requirements_(volshadow::deviceRequirements()) {
    try {
        createInstance(validate);
        pickPhysicalDevice(wanted);
        createDevice();
    } catch (...) {
        release();  // a constructor that throws runs no destructor
        throw;
    }
}

VulkanDevice::~VulkanDevice() {
    release();
}

void VulkanDevice::release() {
    if (device_ != VK_NULL_HANDLE) {
        vkDestroyDevice(device_, nullptr);
        device_ = VK_NULL_HANDLE;
    }
    if (messenger_ != VK_NULL_HANDLE) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(instance_, messenger_, nullptr);
        messenger_ = VK_NULL_HANDLE;
    }
    if (instance_ != VK_NULL_HANDLE) {
        vkDestroyInstance(instance_, nullptr);
        instance_ = VK_NULL_HANDLE;
    }
}

void VulkanDevice::createInstance(bool validate) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "host_engine";
    app.apiVersion = requirements_.apiVersion;

    VkDebugUtilsMessengerCreateInfoEXT messenger{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messenger.pfnUserCallback = countMessage;
    messenger.pUserData = &messages_;
    const VkValidationFeatureEnableEXT synchronization =
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &synchronization;
    features.pNext = &messenger;  // messages of vkCreateInstance itself

    const std::vector<const char*> extensions{VK_EXT_DEBUG_UTILS_EXTENSION_NAME,
                                              VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME};
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    if (validate) {
        if (!hasLayer(kValidationLayer)) {
            fail(std::string("validation was asked for but ") + kValidationLayer +
                 " is not installed (Debian: vulkan-validationlayers)");
        }
        info.pNext = &features;
        info.enabledLayerCount = 1;
        info.ppEnabledLayerNames = &kValidationLayer;
        info.enabledExtensionCount = uint32_t(extensions.size());
        info.ppEnabledExtensionNames = extensions.data();
    }
    HOST_VK(vkCreateInstance(&info, nullptr, &instance_));
    if (validate) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        HOST_VK(create(instance_, &messenger, nullptr, &messenger_));
    }
}

void VulkanDevice::pickPhysicalDevice(const std::string& wanted) {
    uint32_t count = 0;
    HOST_VK(vkEnumeratePhysicalDevices(instance_, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    HOST_VK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()));
    std::string seen;
    int fallback = -1;
    for (size_t i = 0; i < devices.size(); ++i) {
        VkPhysicalDeviceDriverProperties driver{
            VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
        VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
        properties.pNext = &driver;
        vkGetPhysicalDeviceProperties2(devices[i], &properties);
        const std::string name = properties.properties.deviceName;
        seen += "\n  " + name;
        const bool capable = properties.properties.apiVersion >= requirements_.apiVersion &&
                             hasExtensions(devices[i], requirements_.extensions);
        if (!capable) {
            seen += " (lacks Vulkan 1.3 or an extension volshadow needs)";
            continue;
        }
        const bool named = !wanted.empty() && name.find(wanted) != std::string::npos;
        const bool lavapipe = wanted.empty() && driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE;
        if (named || lavapipe) {
            physical_ = devices[i];
            name_ = name;
            return;
        }
        if (fallback < 0) {
            fallback = int(i);
        }
    }
    if (wanted.empty() && fallback >= 0) {
        physical_ = devices[size_t(fallback)];
        VkPhysicalDeviceProperties properties{};
        vkGetPhysicalDeviceProperties(physical_, &properties);
        name_ = properties.deviceName;
        return;
    }
    fail("no usable Vulkan device" +
         (wanted.empty() ? std::string() : " matching '" + wanted + "'") +
         "; devices:" + (seen.empty() ? " none (install mesa-vulkan-drivers)" : seen));
}

void VulkanDevice::createDevice() {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, families.data());
    const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    queueFamily_ = count;
    for (uint32_t i = 0; i < count && queueFamily_ == count; ++i) {
        if ((families[i].queueFlags & needed) == needed) {
            queueFamily_ = i;
        }
    }
    if (queueFamily_ == count) {
        fail("device '" + name_ + "' has no graphics + compute queue");
    }
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue.queueFamilyIndex = queueFamily_;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;

    // Exactly volshadow's features: the chain holds the structure they live in, and
    // volshadow sets its own to VK_TRUE.
    features_.pNext = &features13_;
    volshadow::enableRequiredFeatures(&features_);
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &features_;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    info.enabledExtensionCount = uint32_t(requirements_.extensions.size());
    info.ppEnabledExtensionNames = requirements_.extensions.data();
    HOST_VK(vkCreateDevice(physical_, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
}

volshadow::HostDevice VulkanDevice::hostDevice() const {
    return {.instance = instance_,
            .physicalDevice = physical_,
            .device = device_,
            .queue = queue_,
            .queueFamily = queueFamily_,
            .allocator = nullptr,
            .enabledExtensions = requirements_.extensions,
            .enabledFeatures = &features_};
}

}  // namespace host
