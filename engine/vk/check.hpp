#pragma once
// VK_CHECK stays on in every build type: a failed Vulkan call is reported with the call, the
// result and the source line, never silently ignored in release builds.

#include <vulkan/vulkan_core.h>

namespace vs::vk {

const char* resultName(VkResult result);

/// Throws vs::Error naming `call`, the result, `file` and `line` when `result` is an error.
void checkResult(VkResult result, const char* call, const char* file, int line);

}  // namespace vs::vk

#define VK_CHECK(call) ::vs::vk::checkResult((call), #call, __FILE__, __LINE__)
