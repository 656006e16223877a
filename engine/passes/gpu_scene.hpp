#pragma once
// A scene's data on the GPU: vertex and index buffers, and its textures (material base
// colours and a spot light's projector texture) as sampled RGBA32F images. The indices are
// held twice: as the scene lists them (one DrawRange per glTF primitive) and grouped by
// material (scene::batchByMaterial), so that a frame can draw either way.

#include <memory>
#include <vector>

#include "passes/geometry_settings.hpp"
#include "scene/scene.hpp"
#include "vk/buffer.hpp"
#include "vk/image.hpp"

namespace vs::passes {

class GpuScene {
public:
    GpuScene(vk::Context& context, const scene::Scene& scene);

    const scene::Scene& scene() const { return scene_; }
    bool hasGeometry() const { return indexCount_ > 0; }
    VkBuffer vertexBuffer() const { return vertices_ ? vertices_->handle() : VK_NULL_HANDLE; }
    /// The index buffer the draws of `batching` index; every one holds the whole scene.
    VkBuffer indexBuffer(DrawBatching batching) const;
    /// The draws of the camera pass: the scene's own, or one per material.
    const std::vector<scene::DrawRange>& draws(DrawBatching batching) const;
    uint32_t indexCount() const { return indexCount_; }
    /// The base-colour texture of a material, or a white texel when it has none.
    VkImageView materialTexture(uint32_t material) const;
    /// The spot light's projector texture, or VK_NULL_HANDLE when it has none.
    VkImageView lightTexture() const;

private:
    const scene::Scene& scene_;
    uint32_t indexCount_ = 0;
    std::unique_ptr<vk::Buffer> vertices_;
    std::unique_ptr<vk::Buffer> indices_;
    std::unique_ptr<vk::Buffer> batchedIndices_;
    std::vector<scene::DrawRange> batches_;
    std::vector<std::unique_ptr<vk::Image>> textures_;  // parallel to scene.textures
    std::unique_ptr<vk::Image> white_;
};

}  // namespace vs::passes
