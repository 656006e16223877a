#pragma once
// What the scene passes share: the pipeline library, samplers, the frame constants and the
// scene's GPU data. Owned by the renderer (or a host engine); passes only borrow it.

#include <string>

#include <vulkan/vulkan_core.h>

#include "render/gpu_scene.hpp"
#include "vk/pipeline_library.hpp"

namespace vs::passes {

struct PassResources {
    vk::PipelineLibrary& pipelines;
    VkSampler nearest;  ///< exact texel reads at texel centres
    VkSampler linear;   ///< filtered reads (projector and material textures)
    VkBuffer frameUniforms;
    VkDeviceSize frameUniformBytes;
    const render::GpuScene& gpuScene;
};

/// Which lighting.glsl variant a pass compiles against (shader file suffix).
enum class ShadowVariant { Map2D, Map2DTextured, Cube, None };

ShadowVariant shadowVariantFor(const scene::Scene& scene);
const char* shaderSuffix(ShadowVariant variant);

}  // namespace vs::passes
