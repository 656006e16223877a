#include "vk/pipeline_library.hpp"

#include <fmt/format.h>

namespace vs::vk {

const Pipeline& PipelineLibrary::graphics(const GraphicsPipelineDesc& desc) {
    // The attachment formats and the blend are part of the key: a pass that writes a host's
    // target builds one pipeline per format the host uses.
    std::string key = desc.vertexShader + "+" + desc.fragmentShader;
    for (const VkFormat format : desc.colorFormats) {
        key += fmt::format("|{}", static_cast<int>(format));
    }
    key += fmt::format("|depth {} {} {} {}|blend {}", static_cast<int>(desc.depthFormat),
                       desc.depthTest, desc.depthWrite, static_cast<int>(desc.depthCompare),
                       static_cast<int>(desc.blend));
    std::unique_ptr<Pipeline>& slot = pipelines_[key];
    if (!slot) {
        slot = std::make_unique<Pipeline>(context_, desc);
    }
    return *slot;
}

const Pipeline& PipelineLibrary::compute(const ComputePipelineDesc& desc) {
    std::unique_ptr<Pipeline>& slot = pipelines_[desc.shader];
    if (!slot) {
        slot = std::make_unique<Pipeline>(context_, desc);
    }
    return *slot;
}

}  // namespace vs::vk
