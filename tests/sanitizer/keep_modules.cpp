// Linked only into the sanitizer build's programs that run Vulkan (cmake/Sanitizers.cmake).
//
// LeakSanitizer reports leaks at exit, after the Vulkan loader has unloaded the driver and the
// layers (vkDestroyInstance closes them): the frames of a leak inside lavapipe or the
// validation layer then show as "<unknown module>", and tests/sanitizer/lsan.supp, whose
// entries name those libraries, cannot match them. Opening each library once more with
// RTLD_NODELETE keeps it mapped until the process ends, so the stacks name it. The loader
// still loads and unloads them as it would; this only holds an extra reference.

#include <dlfcn.h>

#include <initializer_list>

namespace {

struct KeepVulkanModulesLoaded {
    KeepVulkanModulesLoaded() {
        // The names the ICD and layer manifests of Debian 12 give; one that is not installed
        // is simply not kept (dlopen returns null, and the handle is not needed otherwise).
        for (const char* library : {"libvulkan_lvp.so", "libVkLayer_khronos_validation.so",
                                    "libVkLayer_MESA_device_select.so"}) {
            static_cast<void>(dlopen(library, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE));
        }
    }
};

const KeepVulkanModulesLoaded keepVulkanModulesLoaded;

}  // namespace
