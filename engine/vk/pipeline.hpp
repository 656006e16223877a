#pragma once
// Pipelines built from the shaders compiled into the binary. Descriptors are pushed
// (VK_KHR_push_descriptor), so a pass needs no pool or set bookkeeping: it names its
// bindings once and pushes the images it was given each time it records.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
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
    /// Empty: taken from the shaders' SPIR-V (shader_reflection.hpp), each binding in the
    /// stages that use it; write them with ShaderWrites.
    std::vector<Binding> bindings;
    uint32_t pushConstantBytes = 0;
};

struct ComputePipelineDesc {
    std::string shader;
    std::vector<Binding> bindings;  ///< empty: from the SPIR-V, as for graphics pipelines
    uint32_t pushConstantBytes = 0;
};

/// A binding of a pipeline's layout and the name the shader gives it ("" when typed in C++).
struct NamedBinding {
    std::string name;
    std::string typeName;
    Binding binding;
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
    const std::vector<NamedBinding>& bindings() const { return bindings_; }
    /// The shader it runs (the fragment shader of a graphics pipeline), for messages.
    const std::string& name() const { return name_; }
    /// The binding the shaders call `name` (a variable, or a uniform block's type), or null.
    const NamedBinding* findBinding(std::string_view name) const;
    /// A compute shader's local_size, from its SPIR-V; {0, 0, 0} for graphics pipelines.
    std::array<uint32_t, 3> workgroupSize() const { return workgroupSize_; }
    /// Workgroups to cover `width` x `height` invocations (rounded up), then vkCmdDispatch.
    void dispatchCovering(VkCommandBuffer cmd, uint32_t width, uint32_t height) const;

private:
    void createLayout(std::vector<NamedBinding> bindings, uint32_t pushBytes,
                      VkShaderStageFlags pushStages);

    Context& context_;
    VkPipelineBindPoint bindPoint_;
    VkShaderStageFlags pushStages_ = 0;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    std::vector<NamedBinding> bindings_;
    std::array<uint32_t, 3> workgroupSize_{0, 0, 0};
    std::string name_;
};

/// The descriptor writes of one draw or dispatch, by the names the GLSL gives its resources
/// (the pipeline's bindings come from the SPIR-V), so C++ types no binding number. A name the
/// shader does not use is skipped (a pass offers what it has; each shader variant takes what
/// it declares); push() fails, naming the shader's resource, when a binding the shader uses
/// was not written, or a name was written with the wrong kind of descriptor.
class ShaderWrites {
public:
    explicit ShaderWrites(const Pipeline& pipeline) : pipeline_(pipeline) {}
    ShaderWrites& sampled(std::string_view name, VkImageView view, VkSampler sampler,
                          VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    ShaderWrites& storageImage(std::string_view name, VkImageView view);
    ShaderWrites& uniformBuffer(std::string_view name, VkBuffer buffer, VkDeviceSize offset,
                                VkDeviceSize range);
    /// Binds the pipeline and pushes the writes.
    void bindAndPush(VkCommandBuffer cmd);
    /// Pushes the writes to the pipeline bound already (a draw loop that binds it once).
    void push(VkCommandBuffer cmd);
    /// bindAndPush, then runs the shader over `width` x `height` pixels: one full-screen
    /// triangle for a graphics pipeline (in the pass's render area), or the workgroups that
    /// cover them for a compute pipeline.
    void cover(VkCommandBuffer cmd, uint32_t width, uint32_t height);

private:
    const NamedBinding* use(std::string_view name, VkDescriptorType type);

    const Pipeline& pipeline_;
    DescriptorWrites writes_;
    std::vector<uint32_t> written_;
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
