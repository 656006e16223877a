#pragma once
// The engine's own raster passes, recorded with dynamic rendering: the shadow map (a
// depth-only draw per layer), the camera's depth pre-pass, and the surface pass that shades
// what the pre-pass kept (depth test EQUAL against it, read-only) through the shadow map.

#include <vector>

#include <vulkan/vulkan_core.h>
#include <glm/glm.hpp>

#include "conventions.hpp"
#include "gpu_memory.hpp"
#include "scene.hpp"

namespace host {

/// shaders/surface.frag's uniform block (std140).
struct Lighting {
    glm::mat4 shadowViewProjection[6];
    glm::vec4 lightPosition;   ///< w: layers
    glm::vec4 lightDirection;  ///< w: cos(outer cone)
    glm::vec4 lightIntensity;  ///< w: cos(inner cone)
    glm::vec4 sigmaT;
};

Lighting lightingOf(const Scene& scene, const ShadowViews& shadow);

class RasterPasses {
public:
    RasterPasses(VkDevice device, VkPhysicalDevice physical, const Scene& scene,
                 uint32_t framesInFlight);
    ~RasterPasses();
    RasterPasses(const RasterPasses&) = delete;
    RasterPasses& operator=(const RasterPasses&) = delete;

    /// The surface pass's descriptor set of frame slot `slot`, reading `lighting` and the
    /// shadow map through `shadowArrayView` (in SHADER_READ_ONLY_OPTIMAL).
    VkDescriptorSet surfaceSet(uint32_t slot, const Buffer& lighting, VkImageView shadowArrayView);

    /// Each layer of `shadowMap` (in DEPTH_ATTACHMENT_OPTIMAL) cleared and drawn.
    void recordShadowMap(VkCommandBuffer cmd, const Image& shadowMap,
                         const ShadowViews& views) const;
    /// `depth` (in DEPTH_ATTACHMENT_OPTIMAL) cleared and drawn.
    void recordDepthPrepass(VkCommandBuffer cmd, const Image& depth,
                            const glm::mat4& viewProjection) const;
    /// `color` (COLOR_ATTACHMENT_OPTIMAL) shaded where `depth` (DEPTH_READ_ONLY_OPTIMAL) has
    /// a surface; the rest cleared to black.
    void recordSurface(VkCommandBuffer cmd, const Image& color, const Image& depth,
                       VkDescriptorSet set, const glm::mat4& viewProjection) const;

private:
    void draw(VkCommandBuffer cmd, VkPipeline pipeline, const glm::mat4& viewProjection,
              uint32_t width, uint32_t height) const;

    VkDevice device_;
    uint32_t indexCount_;
    Buffer vertices_;
    Buffer indices_;
    VkSampler shadowSampler_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> sets_;
    VkPipelineLayout depthLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout surfaceLayout_ = VK_NULL_HANDLE;
    VkPipeline shadowPipeline_ = VK_NULL_HANDLE;
    VkPipeline prepassPipeline_ = VK_NULL_HANDLE;
    VkPipeline surfacePipeline_ = VK_NULL_HANDLE;
};

}  // namespace host
