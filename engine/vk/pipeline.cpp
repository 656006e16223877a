#include "vk/pipeline.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include "core/error.hpp"
#include "core/shader_library.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/shader_reflection.hpp"

namespace vs::vk {

DescriptorWrites& DescriptorWrites::sampled(uint32_t binding, VkImageView view, VkSampler sampler,
                                            VkImageLayout layout) {
    images_.push_back({sampler, view, layout});
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstBinding = binding;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    writes_.push_back(write);
    sources_.emplace_back(images_.size() - 1, true);
    return *this;
}

DescriptorWrites& DescriptorWrites::storageImage(uint32_t binding, VkImageView view) {
    images_.push_back({VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL});
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstBinding = binding;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    writes_.push_back(write);
    sources_.emplace_back(images_.size() - 1, true);
    return *this;
}

DescriptorWrites& DescriptorWrites::uniformBuffer(uint32_t binding, VkBuffer buffer,
                                                  VkDeviceSize offset, VkDeviceSize range) {
    buffers_.push_back({buffer, offset, range});
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstBinding = binding;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    writes_.push_back(write);
    sources_.emplace_back(buffers_.size() - 1, false);
    return *this;
}

const std::vector<VkWriteDescriptorSet>& DescriptorWrites::writes() {
    // The info vectors may have moved while writes were added; point at them only now.
    for (size_t i = 0; i < writes_.size(); ++i) {
        const auto [index, isImage] = sources_[i];
        writes_[i].pImageInfo = isImage ? &images_[index] : nullptr;
        writes_[i].pBufferInfo = isImage ? nullptr : &buffers_[index];
    }
    return writes_;
}

namespace {

class ShaderModule {
public:
    ShaderModule(const Context& context, const std::string& name)
        : device_(context.device()), allocator_(context.allocator()) {
        const ShaderBinary& binary = engineShader(name);
        VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        info.codeSize = binary.code.size_bytes();
        info.pCode = binary.code.data();
        VK_CHECK(vkCreateShaderModule(device_, &info, allocator_, &module_));
    }
    ~ShaderModule() { vkDestroyShaderModule(device_, module_, allocator_); }
    ShaderModule(const ShaderModule&) = delete;
    ShaderModule& operator=(const ShaderModule&) = delete;
    VkShaderModule handle() const { return module_; }

private:
    VkDevice device_;
    const VkAllocationCallbacks* allocator_;
    VkShaderModule module_ = VK_NULL_HANDLE;
};

VkPipelineShaderStageCreateInfo stageInfo(VkShaderStageFlagBits stage, VkShaderModule module) {
    VkPipelineShaderStageCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage = stage;
    info.module = module;
    info.pName = "main";
    return info;
}

// The bindings typed in C++, or, when there are none, those of the shaders' SPIR-V: one per
// binding number, in the stages whose shader uses it.
std::vector<NamedBinding> layoutBindings(
    const std::vector<Binding>& typed,
    std::initializer_list<std::pair<std::string_view, VkShaderStageFlagBits>> shaders) {
    std::vector<NamedBinding> out;
    if (!typed.empty()) {
        for (const Binding& binding : typed) {
            out.push_back({"", "", binding});
        }
        return out;
    }
    for (const auto& [name, stage] : shaders) {
        if (name.empty()) {
            continue;
        }
        for (const ReflectedBinding& reflected : reflectEngineShader(name).bindings) {
            if (reflected.set != 0) {
                fail("shader '{}': descriptor '{}' in set {}: the engine pushes set 0 only", name,
                     reflected.name, reflected.set);
            }
            NamedBinding* same = nullptr;
            for (NamedBinding& existing : out) {
                if (existing.binding.binding == reflected.binding) {
                    same = &existing;
                }
            }
            if (same == nullptr) {
                out.push_back({reflected.name,
                               reflected.typeName,
                               {reflected.binding, reflected.type, VkShaderStageFlags(stage)}});
            } else if (same->binding.type != reflected.type || same->name != reflected.name) {
                fail("shader '{}': binding {} is '{}' here and '{}' in another stage", name,
                     reflected.binding, reflected.name, same->name);
            } else {
                same->binding.stages |= stage;
            }
        }
    }
    return out;
}

}  // namespace

const NamedBinding* Pipeline::findBinding(std::string_view name) const {
    for (const NamedBinding& binding : bindings_) {
        if (!name.empty() && (binding.name == name || binding.typeName == name)) {
            return &binding;
        }
    }
    return nullptr;
}

void Pipeline::dispatchCovering(VkCommandBuffer cmd, uint32_t width, uint32_t height) const {
    if (workgroupSize_[0] == 0) {
        fail("pipeline '{}': dispatchCovering without a compute shader", name_);
    }
    vkCmdDispatch(cmd, (width + workgroupSize_[0] - 1) / workgroupSize_[0],
                  (height + workgroupSize_[1] - 1) / workgroupSize_[1], 1);
}

void Pipeline::createLayout(std::vector<NamedBinding> bindings, uint32_t pushBytes,
                            VkShaderStageFlags pushStages) {
    bindings_ = std::move(bindings);
    std::vector<VkDescriptorSetLayoutBinding> layoutBindings;
    for (const NamedBinding& named : bindings_) {
        const Binding& binding = named.binding;
        VkDescriptorSetLayoutBinding b{};
        b.binding = binding.binding;
        b.descriptorType = binding.type;
        b.descriptorCount = 1;
        b.stageFlags = binding.stages;
        layoutBindings.push_back(b);
    }
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    setInfo.bindingCount = static_cast<uint32_t>(layoutBindings.size());
    setInfo.pBindings = layoutBindings.data();
    VK_CHECK(vkCreateDescriptorSetLayout(context_.device(), &setInfo, context_.allocator(),
                                         &setLayout_));

    pushStages_ = pushStages;
    VkPushConstantRange range{pushStages, 0, pushBytes};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    layoutInfo.pushConstantRangeCount = pushBytes > 0 ? 1 : 0;
    layoutInfo.pPushConstantRanges = &range;
    VK_CHECK(
        vkCreatePipelineLayout(context_.device(), &layoutInfo, context_.allocator(), &layout_));
}

Pipeline::Pipeline(Context& context, const GraphicsPipelineDesc& desc)
    : context_(context),
      bindPoint_(VK_PIPELINE_BIND_POINT_GRAPHICS),
      name_(desc.fragmentShader.empty() ? desc.vertexShader : desc.fragmentShader) {
    if (desc.fragmentShader.empty() && desc.depthFormat == VK_FORMAT_UNDEFINED) {
        fail("graphics pipeline '{}': no fragment shader and no depth output", desc.vertexShader);
    }
    createLayout(
        layoutBindings(desc.bindings, {{desc.vertexShader, VK_SHADER_STAGE_VERTEX_BIT},
                                       {desc.fragmentShader, VK_SHADER_STAGE_FRAGMENT_BIT}}),
        desc.pushConstantBytes, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);

    const ShaderModule vertex(context, desc.vertexShader);
    std::vector<VkPipelineShaderStageCreateInfo> stages{
        stageInfo(VK_SHADER_STAGE_VERTEX_BIT, vertex.handle())};
    std::optional<ShaderModule> fragment;
    if (!desc.fragmentShader.empty()) {
        fragment.emplace(context, desc.fragmentShader);
        stages.push_back(stageInfo(VK_SHADER_STAGE_FRAGMENT_BIT, fragment->handle()));
    }

    VkVertexInputBindingDescription vertexBinding{0, desc.vertexInput.stride,
                                                  VK_VERTEX_INPUT_RATE_VERTEX};
    VkPipelineVertexInputStateCreateInfo vertexInput{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    if (desc.vertexInput.stride > 0) {
        vertexInput.vertexBindingDescriptionCount = 1;
        vertexInput.pVertexBindingDescriptions = &vertexBinding;
        vertexInput.vertexAttributeDescriptionCount =
            static_cast<uint32_t>(desc.vertexInput.attributes.size());
        vertexInput.pVertexAttributeDescriptions = desc.vertexInput.attributes.data();
    }
    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = desc.cull;
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{
        VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = desc.depthTest ? VK_TRUE : VK_FALSE;
    depth.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = desc.depthCompare;
    std::vector<VkPipelineColorBlendAttachmentState> blends(desc.colorFormats.size());
    for (VkPipelineColorBlendAttachmentState& blend : blends) {
        if (desc.blend != Blend::None) {
            blend.blendEnable = VK_TRUE;
            blend.srcColorBlendFactor =
                desc.blend == Blend::Add ? VK_BLEND_FACTOR_ONE : VK_BLEND_FACTOR_ZERO;
            blend.dstColorBlendFactor =
                desc.blend == Blend::Add ? VK_BLEND_FACTOR_ONE : VK_BLEND_FACTOR_SRC_COLOR;
            blend.colorBlendOp = VK_BLEND_OP_ADD;
            blend.srcAlphaBlendFactor = blend.srcColorBlendFactor;
            blend.dstAlphaBlendFactor = blend.dstColorBlendFactor;
            blend.alphaBlendOp = VK_BLEND_OP_ADD;
        }
        blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                               VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    }
    VkPipelineColorBlendStateCreateInfo blend{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = static_cast<uint32_t>(blends.size());
    blend.pAttachments = blends.data();
    const std::array<VkDynamicState, 2> dynamicStates{VK_DYNAMIC_STATE_VIEWPORT,
                                                      VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = static_cast<uint32_t>(dynamicStates.size());
    dynamic.pDynamicStates = dynamicStates.data();
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = static_cast<uint32_t>(desc.colorFormats.size());
    rendering.pColorAttachmentFormats = desc.colorFormats.data();
    rendering.depthAttachmentFormat = desc.depthFormat;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = static_cast<uint32_t>(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout_;
    VK_CHECK(vkCreateGraphicsPipelines(context.device(), VK_NULL_HANDLE, 1, &info,
                                       context.allocator(), &pipeline_));
}

Pipeline::Pipeline(Context& context, const ComputePipelineDesc& desc)
    : context_(context), bindPoint_(VK_PIPELINE_BIND_POINT_COMPUTE), name_(desc.shader) {
    createLayout(layoutBindings(desc.bindings, {{desc.shader, VK_SHADER_STAGE_COMPUTE_BIT}}),
                 desc.pushConstantBytes, VK_SHADER_STAGE_COMPUTE_BIT);
    workgroupSize_ = reflectEngineShader(desc.shader).localSize;
    const ShaderModule module(context, desc.shader);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = stageInfo(VK_SHADER_STAGE_COMPUTE_BIT, module.handle());
    info.layout = layout_;
    VK_CHECK(vkCreateComputePipelines(context.device(), VK_NULL_HANDLE, 1, &info,
                                      context.allocator(), &pipeline_));
}

Pipeline::~Pipeline() {
    vkDestroyPipeline(context_.device(), pipeline_, context_.allocator());
    vkDestroyPipelineLayout(context_.device(), layout_, context_.allocator());
    vkDestroyDescriptorSetLayout(context_.device(), setLayout_, context_.allocator());
}

void Pipeline::bind(VkCommandBuffer cmd) const {
    vkCmdBindPipeline(cmd, bindPoint_, pipeline_);
}

void Pipeline::push(VkCommandBuffer cmd, DescriptorWrites& writes) const {
    const std::vector<VkWriteDescriptorSet>& list = writes.writes();
    context_.cmdPushDescriptorSet(cmd, bindPoint_, layout_, 0, static_cast<uint32_t>(list.size()),
                                  list.data());
}

void Pipeline::pushConstants(VkCommandBuffer cmd, const void* data, uint32_t bytes) const {
    vkCmdPushConstants(cmd, layout_, pushStages_, 0, bytes, data);
}

const NamedBinding* ShaderWrites::use(std::string_view name, VkDescriptorType type) {
    const NamedBinding* binding = pipeline_.findBinding(name);
    if (binding == nullptr) {
        return nullptr;  // this variant of the shader does not use it
    }
    if (binding->binding.type != type) {
        fail(
            "shader '{}': descriptor '{}' (binding {}): written as descriptor type {}, the shader "
            "declares {}",
            pipeline_.name(), name, binding->binding.binding, int(type),
            int(binding->binding.type));
    }
    written_.push_back(binding->binding.binding);
    return binding;
}

ShaderWrites& ShaderWrites::sampled(std::string_view name, VkImageView view, VkSampler sampler,
                                    VkImageLayout layout) {
    if (const NamedBinding* b = use(name, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER)) {
        writes_.sampled(b->binding.binding, view, sampler, layout);
    }
    return *this;
}

ShaderWrites& ShaderWrites::storageImage(std::string_view name, VkImageView view) {
    if (const NamedBinding* b = use(name, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE)) {
        writes_.storageImage(b->binding.binding, view);
    }
    return *this;
}

ShaderWrites& ShaderWrites::uniformBuffer(std::string_view name, VkBuffer buffer,
                                          VkDeviceSize offset, VkDeviceSize range) {
    if (const NamedBinding* b = use(name, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)) {
        writes_.uniformBuffer(b->binding.binding, buffer, offset, range);
    }
    return *this;
}

void ShaderWrites::bindAndPush(VkCommandBuffer cmd) {
    pipeline_.bind(cmd);
    push(cmd);
}

void ShaderWrites::push(VkCommandBuffer cmd) {
    for (const NamedBinding& binding : pipeline_.bindings()) {
        if (std::find(written_.begin(), written_.end(), binding.binding.binding) ==
            written_.end()) {
            fail(
                "shader '{}': descriptor '{}' (binding {}) is used by the shader but was not "
                "written",
                pipeline_.name(), binding.name, binding.binding.binding);
        }
    }
    pipeline_.push(cmd, writes_);
}

void ShaderWrites::cover(VkCommandBuffer cmd, uint32_t width, uint32_t height) {
    bindAndPush(cmd);
    if (pipeline_.workgroupSize()[0] != 0) {
        pipeline_.dispatchCovering(cmd, width, height);
    } else {
        vkCmdDraw(cmd, 3, 1, 0, 0);
    }
}

Sampler::Sampler(Context& context, bool linear)
    : device_(context.device()), allocator_(context.allocator()) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
    info.minFilter = info.magFilter;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.maxLod = VK_LOD_CLAMP_NONE;
    VK_CHECK(vkCreateSampler(device_, &info, allocator_, &sampler_));
}

Sampler::~Sampler() {
    vkDestroySampler(device_, sampler_, allocator_);
}

}  // namespace vs::vk
