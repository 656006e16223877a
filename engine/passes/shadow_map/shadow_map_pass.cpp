#include "passes/shadow_map/shadow_map_pass.hpp"

#include <array>

#include <fmt/format.h>

#include "passes/gpu_scene.hpp"

namespace vs::passes {

namespace {

// Mirrors shaders/shadow/shadow_params.glsl.
struct ShadowParams {
    glm::mat4 viewProjection;
    glm::vec4 origin;
    glm::vec4 forward;
};

constexpr std::array<const char*, 6> kFaceNames{"+x", "-x", "+y", "-y", "+z", "-z"};

vk::GraphicsPipelineDesc pipelineDesc() {
    return {
        .vertexShader = "shadow/shadow_map.vert",
        .fragmentShader = "shadow/shadow_map.frag",
        .colorFormats = {VK_FORMAT_R32_SFLOAT},
        .depthFormat = VK_FORMAT_D32_SFLOAT,
        .vertexInput = {sizeof(scene::Vertex),
                        {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)}}},
        .depthTest = true,
        .depthWrite = true,
        .pushConstantBytes = sizeof(ShadowParams)};
}

}  // namespace

fg::ImageDesc shadowMapDesc(const scene::LightProjection& projection, uint32_t size) {
    return {.width = size,
            .height = size,
            .format = VK_FORMAT_R32_SFLOAT,
            .layers = projection.faces,
            .cube = projection.faces == 6};
}

fg::ImageHandle addShadowMapPasses(fg::FrameGraph& graph, const PassResources& resources,
                                   const scene::LightProjection& projection, uint32_t size,
                                   fg::ImageHandle target) {
    fg::ImageHandle map = target;
    for (uint32_t face = 0; face < projection.faces; ++face) {
        const std::string name =
            projection.faces == 6 ? fmt::format("shadow-map {}", kFaceNames[face]) : "shadow-map";
        graph.addPass(name, fg::PassForm::Fragment, [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
            if (!map.valid()) {
                map = builder.create("shadow-map", shadowMapDesc(projection, size));
            }
            VkClearColorValue far{};
            far.float32[0] = scene::kNoOccluder;
            map = builder.writeColor(map, 0, fg::LoadOp::Clear, far, 0, face);
            const fg::ImageHandle depth = builder.create(
                projection.faces == 6 ? fmt::format("shadow-depth {}", kFaceNames[face])
                                      : "shadow-depth",
                {.width = size, .height = size, .format = VK_FORMAT_D32_SFLOAT});
            (void)builder.writeDepth(depth, fg::LoadOp::Clear, 1.0f);

            const ShadowParams params{
                projection.viewProjection[face], glm::vec4(glm::vec3(projection.origin), 0.0f),
                glm::vec4(glm::vec3(projection.forward),
                          projection.type == scene::LightType::Directional ? 1.0f : 0.0f)};
            return [&resources, params](fg::PassContext& ctx) {
                if (resources.geometry == nullptr || !resources.geometry->hasGeometry()) {
                    return;
                }
                const GpuScene& gpu = *resources.geometry;
                const vk::Pipeline& pipeline = resources.pipelines.graphics(pipelineDesc());
                VkCommandBuffer cmd = ctx.commandBuffer();
                pipeline.bind(cmd);
                pipeline.pushConstants(cmd, params);
                const VkBuffer vertices = gpu.vertexBuffer();
                const VkDeviceSize offset = 0;
                vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
                vkCmdBindIndexBuffer(cmd, gpu.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
                vkCmdDrawIndexed(cmd, uint32_t(gpu.scene().indices.size()), 1, 0, 0, 0);
            };
        });
    }
    return map;
}

}  // namespace vs::passes
