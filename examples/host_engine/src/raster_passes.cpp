#include "raster_passes.hpp"

#include <array>
#include <cmath>
#include <cstring>

#include "check.hpp"
#include "depth_only.vert.h"
#include "pipelines.hpp"
#include "surface.frag.h"
#include "surface.vert.h"

namespace host {

namespace {

template <typename T>
VkDeviceSize bytesOf(const std::vector<T>& data) {
    return data.size() * sizeof(T);
}

VkRenderingAttachmentInfo depthAttachment(VkImageView view, VkImageLayout layout,
                                          VkAttachmentLoadOp load, float clear) {
    VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    a.imageView = view;
    a.imageLayout = layout;
    a.loadOp = load;
    a.storeOp = layout == VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL ? VK_ATTACHMENT_STORE_OP_NONE
                                                                  : VK_ATTACHMENT_STORE_OP_STORE;
    a.clearValue.depthStencil = {clear, 0};
    return a;
}

VkRenderingInfo renderingInfo(uint32_t width, uint32_t height) {
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {width, height}};
    info.layerCount = 1;
    return info;
}

}  // namespace

Lighting lightingOf(const Scene& scene, const ShadowViews& shadow) {
    Lighting l{};
    for (uint32_t k = 0; k < shadow.layers; ++k) {
        l.shadowViewProjection[k] = glm::mat4(shadow.viewProjection[k]);
    }
    const Light& light = scene.light;
    l.lightPosition = glm::vec4(glm::vec3(light.position), float(shadow.layers));
    l.lightDirection = glm::vec4(glm::vec3(light.direction), float(std::cos(light.outerConeAngle)));
    l.lightIntensity = glm::vec4(glm::vec3(light.intensity), float(std::cos(light.innerConeAngle)));
    if (scene.medium) {
        l.sigmaT = glm::vec4(glm::vec3(scene.medium->sigmaS + scene.medium->sigmaA), 0.0f);
    }
    return l;
}

RasterPasses::RasterPasses(VkDevice device, VkPhysicalDevice physical, const Scene& scene,
                           uint32_t framesInFlight)
    : device_(device),
      indexCount_(uint32_t(scene.indices.size())),
      vertices_(device, physical, bytesOf(scene.vertices), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT),
      indices_(device, physical, bytesOf(scene.indices), VK_BUFFER_USAGE_INDEX_BUFFER_BIT) {
    std::memcpy(vertices_.mapped(), scene.vertices.data(), bytesOf(scene.vertices));
    std::memcpy(indices_.mapped(), scene.indices.data(), bytesOf(scene.indices));
    VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler.magFilter = VK_FILTER_NEAREST;
    sampler.minFilter = VK_FILTER_NEAREST;
    sampler.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler.compareEnable = VK_TRUE;
    sampler.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;  // lit: reference <= stored (standard Z)
    HOST_VK(vkCreateSampler(device, &sampler, nullptr, &shadowSampler_));

    const std::array<VkDescriptorSetLayoutBinding, 2> bindings{{
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    }};
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = uint32_t(bindings.size());
    setInfo.pBindings = bindings.data();
    HOST_VK(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout_));
    const std::array<VkDescriptorPoolSize, 2> sizes{{
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, framesInFlight},
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, framesInFlight},
    }};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = framesInFlight;
    poolInfo.poolSizeCount = uint32_t(sizes.size());
    poolInfo.pPoolSizes = sizes.data();
    HOST_VK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool_));
    sets_.resize(framesInFlight);
    const std::vector<VkDescriptorSetLayout> layouts(framesInFlight, setLayout_);
    VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocate.descriptorPool = pool_;
    allocate.descriptorSetCount = framesInFlight;
    allocate.pSetLayouts = layouts.data();
    HOST_VK(vkAllocateDescriptorSets(device, &allocate, sets_.data()));

    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4)};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    HOST_VK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &depthLayout_));
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    HOST_VK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &surfaceLayout_));

    shadowPipeline_ = makePipeline(device, {.layout = depthLayout_,
                                            .vertexShader = spv_depth_only_vert,
                                            .depthFormat = kShadowFormat,
                                            .depthCompare = kShadowDepthTest});
    prepassPipeline_ = makePipeline(device, {.layout = depthLayout_,
                                             .vertexShader = spv_depth_only_vert,
                                             .depthFormat = kCameraDepthFormat,
                                             .depthCompare = kCameraDepthTest});
    surfacePipeline_ = makePipeline(device, {.layout = surfaceLayout_,
                                             .vertexShader = spv_surface_vert,
                                             .fragmentShader = spv_surface_frag,
                                             .vertexAttributes = 3,
                                             .colorFormat = kSurfaceFormat,
                                             .depthFormat = kCameraDepthFormat,
                                             .depthCompare = VK_COMPARE_OP_EQUAL,
                                             .depthWrite = false});
}

RasterPasses::~RasterPasses() {
    for (VkPipeline p : {shadowPipeline_, prepassPipeline_, surfacePipeline_}) {
        vkDestroyPipeline(device_, p, nullptr);
    }
    vkDestroyPipelineLayout(device_, depthLayout_, nullptr);
    vkDestroyPipelineLayout(device_, surfaceLayout_, nullptr);
    vkDestroyDescriptorPool(device_, pool_, nullptr);
    vkDestroyDescriptorSetLayout(device_, setLayout_, nullptr);
    vkDestroySampler(device_, shadowSampler_, nullptr);
}

VkDescriptorSet RasterPasses::surfaceSet(uint32_t slot, const Buffer& lighting,
                                         VkImageView shadowArrayView) {
    const VkDescriptorBufferInfo buffer{lighting.handle(), 0, sizeof(Lighting)};
    const VkDescriptorImageInfo image{shadowSampler_, shadowArrayView,
                                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    std::array<VkWriteDescriptorSet, 2> writes{};
    for (uint32_t i = 0; i < 2; ++i) {
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = sets_.at(slot);
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
    }
    writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    writes[0].pBufferInfo = &buffer;
    writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    writes[1].pImageInfo = &image;
    vkUpdateDescriptorSets(device_, uint32_t(writes.size()), writes.data(), 0, nullptr);
    return sets_[slot];
}

void RasterPasses::draw(VkCommandBuffer cmd, VkPipeline pipeline, const glm::mat4& viewProjection,
                        uint32_t width, uint32_t height) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkViewport viewport{0, 0, float(width), float(height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    const VkPipelineLayout layout = pipeline == surfacePipeline_ ? surfaceLayout_ : depthLayout_;
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4),
                       &viewProjection);
    const VkBuffer vertices = vertices_.handle();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(cmd, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, indexCount_, 1, 0, 0, 0);
}

void RasterPasses::recordShadowMap(VkCommandBuffer cmd, const Image& shadowMap,
                                   const ShadowViews& views) const {
    const uint32_t size = shadowMap.info().width;
    for (uint32_t layer = 0; layer < views.layers; ++layer) {
        const VkImageView view =
            views.layers > 1 ? shadowMap.subresourceViews().at(layer) : shadowMap.view();
        const VkRenderingAttachmentInfo depth =
            depthAttachment(view, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                            VK_ATTACHMENT_LOAD_OP_CLEAR, kShadowClear);
        VkRenderingInfo info = renderingInfo(size, size);
        info.pDepthAttachment = &depth;
        vkCmdBeginRendering(cmd, &info);
        draw(cmd, shadowPipeline_, glm::mat4(views.viewProjection[layer]), size, size);
        vkCmdEndRendering(cmd);
    }
}

void RasterPasses::recordDepthPrepass(VkCommandBuffer cmd, const Image& depth,
                                      const glm::mat4& viewProjection) const {
    const VkRenderingAttachmentInfo attachment =
        depthAttachment(depth.view(), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                        VK_ATTACHMENT_LOAD_OP_CLEAR, kCameraDepthClear);
    VkRenderingInfo info = renderingInfo(depth.info().width, depth.info().height);
    info.pDepthAttachment = &attachment;
    vkCmdBeginRendering(cmd, &info);
    draw(cmd, prepassPipeline_, viewProjection, depth.info().width, depth.info().height);
    vkCmdEndRendering(cmd);
}

void RasterPasses::recordSurface(VkCommandBuffer cmd, const Image& color, const Image& depth,
                                 VkDescriptorSet set, const glm::mat4& viewProjection) const {
    VkRenderingAttachmentInfo target{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    target.imageView = color.view();
    target.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    target.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    target.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    target.clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
    const VkRenderingAttachmentInfo depthRead = depthAttachment(
        depth.view(), VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, VK_ATTACHMENT_LOAD_OP_LOAD, 0.0f);
    VkRenderingInfo info = renderingInfo(color.info().width, color.info().height);
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &target;
    info.pDepthAttachment = &depthRead;
    vkCmdBeginRendering(cmd, &info);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, surfaceLayout_, 0, 1, &set, 0,
                            nullptr);
    draw(cmd, surfacePipeline_, viewProjection, color.info().width, color.info().height);
    vkCmdEndRendering(cmd);
}

}  // namespace host
