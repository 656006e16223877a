// volshadow/device.hpp: the public face of vk/device_requirements.
#include "volshadow/device.hpp"
#include "vk/device_requirements.hpp"

namespace volshadow {

DeviceRequirements deviceRequirements() {
    DeviceRequirements out;
    out.apiVersion = vs::vk::kRequiredApiVersion;
    for (const char* extension : vs::vk::requiredDeviceExtensions()) {
        out.extensions.push_back(extension);
    }
    for (const vs::vk::RequiredFeature& feature : vs::vk::requiredFeatures()) {
        out.features.emplace_back(feature.name);
    }
    return out;
}

void enableRequiredFeatures(void* deviceCreateInfoPNext) {
    vs::vk::enableRequiredFeatures(deviceCreateInfoPNext);
}

}  // namespace volshadow
