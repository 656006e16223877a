#include "host_stand_in/host_raster.hpp"

#include <fmt/format.h>

#include "fg/frame_graph.hpp"
#include "fg/vulkan_backend.hpp"
#include "passes/shadow_map/shadow_params.hpp"
#include "scene/scene.hpp"
#include "vk/pipeline.hpp"
#include "vk/pipeline_library.hpp"

namespace vs::host_stand_in {

vk::Access hostDepthReadable() {
    return {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
            "host-input"};
}

std::unique_ptr<vk::Image> rasterDepth(vk::Context& context, const passes::GpuScene& scene,
                                       std::span<const glm::mat4> viewProjections, uint32_t width,
                                       uint32_t height, VkFormat format, bool reversed) {
    const uint32_t layers = static_cast<uint32_t>(viewProjections.size());
    auto image = std::make_unique<vk::Image>(
        context,
        vk::ImageDesc{.width = width, .height = height, .format = format, .layers = layers},
        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
            VK_IMAGE_USAGE_TRANSFER_SRC_BIT);  // read back by the linear-depth tests
    vk::PipelineLibrary pipelines(context);
    fg::FrameGraph graph;
    fg::ImageHandle depth =
        graph.importImage("host depth", image->physical(), vk::access::kNone, hostDepthReadable());
    for (uint32_t layer = 0; layer < layers; ++layer) {
        graph.addPass(
            fmt::format("host raster {}", layer), fg::PassForm::Fragment,
            [&](fg::PassBuilder& b) -> fg::ExecuteFn {
                depth = b.writeDepth(depth, fg::LoadOp::Clear, reversed ? 0.0f : 1.0f, layer);
                // The shadow-map vertex shader projects with the matrix alone.
                const passes::ShadowParams params{viewProjections[layer], glm::vec4(0.0f),
                                                  glm::vec4(0.0f)};
                return [&pipelines, &scene, params, format, reversed](fg::PassContext& ctx) {
                    const vk::Pipeline& pipeline = pipelines.graphics(
                        {.vertexShader = "shadow/shadow_map.vert",
                         .fragmentShader = "",
                         .depthFormat = format,
                         .vertexInput = {sizeof(scene::Vertex),
                                         {{0, 0, VK_FORMAT_R32G32B32_SFLOAT,
                                           offsetof(scene::Vertex, position)}}},
                         .depthTest = true,
                         .depthWrite = true,
                         .depthCompare = reversed ? VK_COMPARE_OP_GREATER_OR_EQUAL
                                                  : VK_COMPARE_OP_LESS_OR_EQUAL,
                         .pushConstantBytes = sizeof(passes::ShadowParams)});
                    VkCommandBuffer cmd = ctx.commandBuffer();
                    pipeline.bind(cmd);
                    pipeline.pushConstants(cmd, params);
                    const VkBuffer vertices = scene.vertexBuffer();
                    const VkDeviceSize offset = 0;
                    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
                    vkCmdBindIndexBuffer(cmd, scene.indexBuffer(passes::DrawBatching::PerNode), 0,
                                         VK_INDEX_TYPE_UINT32);
                    vkCmdDrawIndexed(cmd, uint32_t(scene.scene().indices.size()), 1, 0, 0, 0);
                };
            });
    }
    graph.compile();
    fg::TransientPool pool(context);
    (void)fg::runGraph(context, graph, pool);
    return image;
}

}  // namespace vs::host_stand_in
