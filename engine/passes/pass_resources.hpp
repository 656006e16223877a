#pragma once
// What the passes of a frame share: the pipeline library, samplers, the frame constants, the
// volume being lit (camera, light, medium) and, for the geometry passes, the scene's GPU data.
// Owned by the renderer (or by the library object a host engine holds); passes only borrow it.

#include <vulkan/vulkan_core.h>

#include "passes/geometry_settings.hpp"
#include "scene/scene.hpp"
#include "vk/pipeline_library.hpp"

namespace vs::passes {

class GpuScene;

struct PassResources {
    vk::PipelineLibrary& pipelines;
    VkSampler nearest;  ///< exact texel reads at texel centres
    VkSampler linear;   ///< filtered reads (projector and material textures)
    VkBuffer frameUniforms;
    VkDeviceSize frameUniformBytes;
    /// The camera, the light and the medium the volumetric passes light. Its geometry, if any,
    /// is drawn only by the geometry passes (shadow map, camera), through `geometry`.
    const scene::Scene& scene;
    /// Whether a shadow map is bound: something casts shadows into the light's view. A host
    /// hands in its own map; volshadow's renderer has one when the scene has geometry.
    bool shadowed = false;
    /// The spot light's projector texture, or VK_NULL_HANDLE.
    VkImageView lightTexture = VK_NULL_HANDLE;
    /// Vertex, index and material data of the geometry passes; null where a host draws them.
    const GpuScene* geometry = nullptr;
    /// How the geometry passes draw `geometry`.
    GeometrySettings geometrySettings;
};

/// Which lighting.glsl variant a pass compiles against (shader file suffix).
enum class ShadowVariant { Map2D, Map2DTextured, Cube, None };

ShadowVariant shadowVariantFor(const PassResources& resources);
const char* shaderSuffix(ShadowVariant variant);

}  // namespace vs::passes
