#pragma once
// Graphics pipelines for dynamic rendering, from the SPIR-V compiled into the binary.

#include <cstdint>
#include <span>

#include <vulkan/vulkan_core.h>

namespace host {

struct PipelineDesc {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    std::span<const uint32_t> vertexShader;
    std::span<const uint32_t> fragmentShader;  ///< empty: depth only
    uint32_t vertexAttributes = 1;             ///< host::Vertex's first N vec3 members
    VkFormat colorFormat = VK_FORMAT_UNDEFINED;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    VkCompareOp depthCompare = VK_COMPARE_OP_ALWAYS;
    bool depthWrite = true;
};

VkPipeline makePipeline(VkDevice device, const PipelineDesc& desc);

}  // namespace host
