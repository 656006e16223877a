#include "vk/context.hpp"

#include <array>
#include <cstdlib>
#include <cstring>

#include "core/error.hpp"
#include "vk/check.hpp"
#include "vk/device_requirements.hpp"

namespace vs::vk {

void ValidationLog::add(std::string message) {
    std::lock_guard lock(mutex_);
    messages_.push_back(std::move(message));
}

size_t ValidationLog::count() const {
    std::lock_guard lock(mutex_);
    return messages_.size();
}

std::vector<std::string> ValidationLog::messages() const {
    std::lock_guard lock(mutex_);
    return messages_;
}

void ValidationLog::clear() {
    std::lock_guard lock(mutex_);
    messages_.clear();
}

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT types,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                              void* user) {
    // Info and verbose messages are chatter; warnings and errors are defects.
    const bool serious = (severity & (VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                      VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) != 0;
    const bool fromValidation = (types & (VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                          VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT)) != 0;
    if (serious && fromValidation) {
        std::string text = fmt::format("[{}] {}", data->pMessageIdName ? data->pMessageIdName : "",
                                       data->pMessage ? data->pMessage : "");
        fmt::print(stderr, "validation: {}\n", text);
        static_cast<ValidationLog*>(user)->add(std::move(text));
    }
    return VK_FALSE;
}

bool envFlag(const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr && std::strcmp(value, "0") != 0 && value[0] != '\0';
}

bool layerAvailable(const char* name) {
    uint32_t count = 0;
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
    std::vector<VkLayerProperties> layers(count);
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
    for (const VkLayerProperties& layer : layers) {
        if (std::strcmp(layer.layerName, name) == 0) {
            return true;
        }
    }
    return false;
}

}  // namespace

Context::Context(const ContextOptions& options) {
    validate_ = options.validate || envFlag("VOLSHADOW_VALIDATE");
    if (options.log != nullptr) {
        log_ = options.log;
    }
    std::string wanted = options.device;
    if (wanted.empty()) {
        if (const char* env = std::getenv("VOLSHADOW_DEVICE")) {
            wanted = env;
        }
    }
    try {
        createInstance(options.instanceExtensions);
        pickPhysicalDevice(wanted);
        createDevice(options.deviceExtensions);
    } catch (...) {
        // The destructor does not run for a constructor that throws.
        release();
        throw;
    }
}

Context::Context(const HostDevice& host)
    : hostOwned_(true),
      allocator_(host.allocator),
      instance_(host.instance),
      physicalDevice_(host.physicalDevice),
      device_(host.device),
      queue_(host.queue),
      queueFamily_(host.queueFamily) {
    if (instance_ == VK_NULL_HANDLE || physicalDevice_ == VK_NULL_HANDLE ||
        device_ == VK_NULL_HANDLE || queue_ == VK_NULL_HANDLE) {
        fail("HostDevice: instance, physicalDevice, device and queue must all be set");
    }
    checkDevice(physicalDevice_,
                {.extensions = host.enabledExtensions, .featureChain = host.enabledFeatures});
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &driver;
    vkGetPhysicalDeviceProperties2(physicalDevice_, &props);
    properties_ = props.properties;
    driverId_ = driver.driverID;
    loadDeviceFunctions();
}

Context::~Context() {
    release();
}

void Context::release() {
    if (device_ != VK_NULL_HANDLE && commandPool_ != VK_NULL_HANDLE) {
        vkDeviceWaitIdle(device_);
        vkDestroyCommandPool(device_, commandPool_, allocator_);
        commandPool_ = VK_NULL_HANDLE;
    }
    if (hostOwned_) {
        return;  // the instance and device are the host's
    }
    if (device_ != VK_NULL_HANDLE) {
        vkDeviceWaitIdle(device_);
        vkDestroyDevice(device_, allocator_);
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

void Context::createInstance(const std::vector<const char*>& extraExtensions) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "volshadow";
    app.pEngineName = "volshadow";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> layers;
    std::vector<const char*> extensions = extraExtensions;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                    VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = onDebugMessage;
    messengerInfo.pUserData = log_;

    const std::array<VkValidationFeatureEnableEXT, 1> enabled{
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = static_cast<uint32_t>(enabled.size());
    features.pEnabledValidationFeatures = enabled.data();

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    if (validate_) {
        if (!layerAvailable(kValidationLayer)) {
            fail(
                "validation was requested but {} is not installed (Debian package "
                "vulkan-validationlayers; run tools/setup.sh)",
                kValidationLayer);
        }
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
        // Messages during vkCreateInstance itself reach this chained messenger.
        features.pNext = &messengerInfo;
        info.pNext = &features;
    }
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VK_CHECK(vkCreateInstance(&info, nullptr, &instance_));

    if (validate_) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        VK_CHECK(create(instance_, &messengerInfo, nullptr, &messenger_));
    }
}

void Context::pickPhysicalDevice(const std::string& wanted) {
    uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()));
    if (devices.empty()) {
        fail("no Vulkan device found: install mesa-vulkan-drivers (lavapipe) with tools/setup.sh");
    }

    std::vector<std::string> names;
    std::vector<VkDriverId> drivers;
    for (VkPhysicalDevice device : devices) {
        VkPhysicalDeviceDriverProperties driver{
            VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
        VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
        props.pNext = &driver;
        vkGetPhysicalDeviceProperties2(device, &props);
        names.emplace_back(props.properties.deviceName);
        drivers.push_back(driver.driverID);
    }

    size_t chosen = devices.size();
    if (wanted.empty()) {
        for (size_t i = 0; i < devices.size(); ++i) {
            if (drivers[i] == VK_DRIVER_ID_MESA_LLVMPIPE) {
                chosen = i;
                break;
            }
        }
        if (chosen == devices.size()) {
            chosen = 0;
        }
    } else {
        char* end = nullptr;
        const unsigned long index = std::strtoul(wanted.c_str(), &end, 10);
        if (end != wanted.c_str() && *end == '\0') {
            chosen = index;
        } else {
            for (size_t i = 0; i < devices.size(); ++i) {
                if (names[i].find(wanted) != std::string::npos) {
                    chosen = i;
                    break;
                }
            }
        }
        if (chosen >= devices.size()) {
            std::string list;
            for (size_t i = 0; i < names.size(); ++i) {
                list += fmt::format("\n  {}: {}", i, names[i]);
            }
            fail("no Vulkan device matches '{}' (from --device or VOLSHADOW_DEVICE); devices:{}",
                 wanted, list);
        }
    }
    physicalDevice_ = devices[chosen];
    driverId_ = drivers[chosen];
    vkGetPhysicalDeviceProperties(physicalDevice_, &properties_);
    if (properties_.apiVersion < kRequiredApiVersion) {
        fail("device '{}' supports Vulkan {}.{}; volshadow needs {}.{}", names[chosen],
             VK_API_VERSION_MAJOR(properties_.apiVersion),
             VK_API_VERSION_MINOR(properties_.apiVersion),
             VK_API_VERSION_MAJOR(kRequiredApiVersion), VK_API_VERSION_MINOR(kRequiredApiVersion));
    }
}

void Context::createDevice(const std::vector<const char*>& extraExtensions) {
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, families.data());
    bool found = false;
    for (uint32_t i = 0; i < familyCount; ++i) {
        const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & needed) == needed && families[i].timestampValidBits > 0) {
            queueFamily_ = i;
            found = true;
            break;
        }
    }
    if (!found) {
        fail("device '{}' has no graphics+compute queue with timestamps", properties_.deviceName);
    }

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;

    const RequiredFeatureChain features;
    const std::span<const char* const> required = requiredDeviceExtensions();
    deviceExtensions_.assign(required.begin(), required.end());
    deviceExtensions_.insert(deviceExtensions_.end(), extraExtensions.begin(),
                             extraExtensions.end());
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &features.features;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = static_cast<uint32_t>(deviceExtensions_.size());
    info.ppEnabledExtensionNames = deviceExtensions_.data();
    VK_CHECK(vkCreateDevice(physicalDevice_, &info, allocator_, &device_));
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
    loadDeviceFunctions();
}

void Context::loadDeviceFunctions() {
    cmdPushDescriptorSet = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));
    if (cmdPushDescriptorSet == nullptr) {
        fail("device '{}' lacks {}", properties_.deviceName, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
    }
}

uint32_t Context::memoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const {
    VkPhysicalDeviceMemoryProperties memory{};
    vkGetPhysicalDeviceMemoryProperties(physicalDevice_, &memory);
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
        if ((typeBits & (1u << i)) != 0 &&
            (memory.memoryTypes[i].propertyFlags & required) == required) {
            return i;
        }
    }
    fail("device '{}' has no memory type with properties 0x{:x} among 0x{:x}",
         properties_.deviceName, required, typeBits);
}

void Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
    submitAndWaitInParts([&](VkCommandBuffer cmd, const CutFn&) { record(cmd); });
}

void Context::submitAndWaitInParts(
    const std::function<void(VkCommandBuffer, const CutFn&)>& record) {
    if (commandPool_ == VK_NULL_HANDLE) {
        // Made on first use: a host's device gets no pool unless a tool path needs one.
        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        poolInfo.queueFamilyIndex = queueFamily_;
        VK_CHECK(vkCreateCommandPool(device_, &poolInfo, allocator_, &commandPool_));
    }
    struct FreeOnExit {
        VkDevice device;
        VkCommandPool pool;
        std::vector<VkCommandBuffer> buffers;
        ~FreeOnExit() {
            if (!buffers.empty()) {
                vkFreeCommandBuffers(device, pool, static_cast<uint32_t>(buffers.size()),
                                     buffers.data());
            }
        }
    } owned{device_, commandPool_, {}};
    const auto begin = [&]() {
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = commandPool_;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VK_CHECK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
        owned.buffers.push_back(cmd);
        VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        VK_CHECK(vkBeginCommandBuffer(cmd, &info));
        return cmd;
    };
    const auto submit = [&](VkCommandBuffer cmd) {
        VK_CHECK(vkEndCommandBuffer(cmd));
        VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cmdInfo.commandBuffer = cmd;
        VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        info.commandBufferInfoCount = 1;
        info.pCommandBufferInfos = &cmdInfo;
        VK_CHECK(vkQueueSubmit2(queue_, 1, &info, VK_NULL_HANDLE));
        ++submissions_;
        VK_CHECK(vkQueueWaitIdle(queue_));
    };
    VkCommandBuffer current = begin();
    const CutFn cut = [&](VkCommandBuffer cmd) {
        submit(cmd);
        current = begin();
        return current;
    };
    record(current, cut);
    submit(current);
}

}  // namespace vs::vk
