#include "vk/pipeline_library.hpp"

namespace vs::vk {

const Pipeline& PipelineLibrary::graphics(const GraphicsPipelineDesc& desc) {
    std::unique_ptr<Pipeline>& slot = pipelines_[desc.vertexShader + "+" + desc.fragmentShader];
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
