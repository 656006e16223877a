#include "passes/gpu_scene.hpp"

#include <cstring>

#include "scene/draw_batches.hpp"

namespace vs::passes {

namespace {

std::unique_ptr<vk::Image> uploadTexture(vk::Context& context, uint32_t width, uint32_t height,
                                         std::span<const float> rgba) {
    auto image =
        std::make_unique<vk::Image>(context, vk::ImageDesc{.width = width, .height = height},
                                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    vk::uploadImage(context, *image, std::as_bytes(rgba), vk::access::kSampledFragment);
    return image;
}

template <typename T>
std::unique_ptr<vk::Buffer> uploadBuffer(vk::Context& context, const std::vector<T>& data,
                                         VkBufferUsageFlags usage) {
    auto buffer = std::make_unique<vk::Buffer>(context, data.size() * sizeof(T), usage);
    std::memcpy(buffer->mapped(), data.data(), data.size() * sizeof(T));
    return buffer;
}

}  // namespace

GpuScene::GpuScene(vk::Context& context, const scene::Scene& scene) : scene_(scene) {
    if (scene.hasGeometry()) {
        vertices_ = uploadBuffer(context, scene.vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        indices_ = uploadBuffer(context, scene.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
        indexCount_ = static_cast<uint32_t>(scene.indices.size());
        scene::DrawBatches batches = scene::batchByMaterial(scene);
        batchedIndices_ = uploadBuffer(context, batches.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
        batches_ = std::move(batches.draws);
    }
    for (const scene::Texture& texture : scene.textures) {
        textures_.push_back(uploadTexture(context, texture.width, texture.height, texture.rgba));
    }
    const std::array<float, 4> white{1.0f, 1.0f, 1.0f, 1.0f};
    white_ = uploadTexture(context, 1, 1, white);
}

VkBuffer GpuScene::indexBuffer(DrawBatching batching) const {
    const std::unique_ptr<vk::Buffer>& buffer =
        batching == DrawBatching::PerMaterial ? batchedIndices_ : indices_;
    return buffer ? buffer->handle() : VK_NULL_HANDLE;
}

const std::vector<scene::DrawRange>& GpuScene::draws(DrawBatching batching) const {
    return batching == DrawBatching::PerMaterial ? batches_ : scene_.draws;
}

VkImageView GpuScene::materialTexture(uint32_t material) const {
    const std::optional<uint32_t> texture = scene_.materials.at(material).baseColorTexture;
    return texture ? textures_.at(*texture)->view() : white_->view();
}

VkImageView GpuScene::lightTexture() const {
    return scene_.light.texture ? textures_.at(*scene_.light.texture)->view() : VK_NULL_HANDLE;
}

}  // namespace vs::passes
