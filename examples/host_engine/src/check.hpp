#pragma once
// Errors of the example: a failed Vulkan call names the call and its result.

#include <stdexcept>
#include <string>

#include <vulkan/vulkan_core.h>

namespace host {

struct Failure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

[[noreturn]] inline void fail(const std::string& message) {
    throw Failure(message);
}

inline void check(VkResult result, const char* call) {
    if (result != VK_SUCCESS) {
        fail(std::string(call) + " failed: VkResult " + std::to_string(int(result)));
    }
}

}  // namespace host

#define HOST_VK(call) ::host::check((call), #call)
