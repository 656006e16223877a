#pragma once
// Pipelines built from the shaders compiled into the binary. Descriptors are pushed
// (VK_KHR_push_descriptor), so a pass needs no pool or set bookkeeping: it names its
// bindings once and pushes the images it was given each time it records.

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

namespace vs::vk {

class Context;

struct Binding {
    uint32_t binding = 0;
    VkDescriptorType type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT;
};

struct VertexInput {
    uint32_t stride = 0;  ///< 0 = no vertex buffer (the shader makes its own positions)
    std::vector<VkVertexInputAttributeDescription> attributes;
};

/// Fixed-function blending of every colour attachment (none: the shader's output replaces it).
enum class Blend {
    None,
    Add,       ///< target += output (ONE, ONE)
    Multiply,  ///< target *= output (ZERO, SRC_COLOR)
};

struct GraphicsPipelineDesc {
    std::string vertexShader = "common/fullscreen.vert";
    std::string fragmentShader;
    std::vector<VkFormat> colorFormats;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    VertexInput vertexInput;
    VkCullModeFlags cull = VK_CULL_MODE_NONE;
    bool depthTest = false;
    bool depthWrite = false;
    /// LESS_OR_EQUAL for standard depth; a reversed-depth rasteriser passes GREATER_OR_EQUAL.
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    Blend blend = Blend::None;
    std::vector<Binding> bindings;
    uint32_t pushConstantBytes = 0;
};

struct ComputePipelineDesc {
    std::string shader;
    std::vector<Binding> bindings;
    uint32_t pushConstantBytes = 0;
};

/// Collects the descriptor writes of one draw or dispatch.
class DescriptorWrites {
public:
    /// `layout`: the one the image is in when the draw reads it (a host's depth buffer may be
    /// handed over in DEPTH_READ_ONLY_OPTIMAL or GENERAL).
    DescriptorWrites& sampled(uint32_t binding, VkImageView view, VkSampler sampler,
                              VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    DescriptorWrites& storageImage(uint32_t binding, VkImageView view);
    DescriptorWrites& uniformBuffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                    VkDeviceSize range);
    const std::vector<VkWriteDescriptorSet>& writes();

private:
    // Stable addresses: VkWriteDescriptorSet points into these.
    std::vector<VkDescriptorImageInfo> images_;
    std::vector<VkDescriptorBufferInfo> buffers_;
    std::vector<VkWriteDescriptorSet> writes_;
    std::vector<std::pair<size_t, bool>> sources_;  // index into images_/buffers_, is image
};

class Pipeline {
public:
    Pipeline(Context& context, const GraphicsPipelineDesc& desc);
    Pipeline(Context& context, const ComputePipelineDesc& desc);
    ~Pipeline();
    Pipeline(const Pipeline&) = delete;
    Pipeline& operator=(const Pipeline&) = delete;

    void bind(VkCommandBuffer cmd) const;
    void push(VkCommandBuffer cmd, DescriptorWrites& writes) const;
    void pushConstants(VkCommandBuffer cmd, const void* data, uint32_t bytes) const;
    template <typename T>
    void pushConstants(VkCommandBuffer cmd, const T& value) const {
        pushConstants(cmd, &value, sizeof(T));
    }

    VkPipeline handle() const { return pipeline_; }
    VkPipelineLayout layout() const { return layout_; }

private:
    void createLayout(const std::vector<Binding>& bindings, uint32_t pushBytes,
                      VkShaderStageFlags pushStages);

    Context& context_;
    VkPipelineBindPoint bindPoint_;
    VkShaderStageFlags pushStages_ = 0;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
};

/// A sampler that clamps to the edge; `linear` false gives exact texel reads at texel centres.
class Sampler {
public:
    Sampler(Context& context, bool linear);
    ~Sampler();
    Sampler(const Sampler&) = delete;
    Sampler& operator=(const Sampler&) = delete;
    VkSampler handle() const { return sampler_; }

private:
    VkDevice device_;
    const VkAllocationCallbacks* allocator_;
    VkSampler sampler_ = VK_NULL_HANDLE;
};

}  // namespace vs::vk
