#include "passes/shadow_map/shadow_map_pass.hpp"

#include <array>

#include <fmt/format.h>

#include "passes/gpu_scene.hpp"
#include "passes/shadow_map/shadow_params.hpp"

namespace vs::passes {

namespace {

constexpr std::array<const char*, 6> kFaceNames{"+x", "-x", "+y", "-y", "+z", "-z"};

/// The shadow-map pass, or (depthOnly) its geometry's depth alone.
vk::GraphicsPipelineDesc pipelineDesc(bool depthOnly) {
    if (depthOnly) {
        return {.vertexShader = "shadow/depth_only.vert",
                .fragmentShader = "common/depth_only.frag",
                .depthFormat = VK_FORMAT_D32_SFLOAT,
                .vertexInput = {sizeof(scene::Vertex),
                                {{0, 0, VK_FORMAT_R32G32B32_SFLOAT,
                                  offsetof(scene::Vertex, position)}}},
                .depthTest = true,
                .depthWrite = true,
                .pushConstantBytes = sizeof(ShadowParams)};
    }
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

namespace {

/// The shadow-map passes, one per face; with `depthOnly` the bare depth-only passes of the same
/// geometry instead (no map written; kept though nothing reads them).
fg::ImageHandle addLightPasses(fg::FrameGraph& graph, const PassResources& resources,
                               const scene::LightProjection& projection, uint32_t size,
                               fg::ImageHandle target, bool depthOnly) {
    fg::ImageHandle map = target;
    const char* prefix = depthOnly ? "depth-only light" : "shadow-map";
    for (uint32_t face = 0; face < projection.faces; ++face) {
        const std::string name =
            projection.faces == 6 ? fmt::format("{} {}", prefix, kFaceNames[face]) : prefix;
        graph.addPass(name, fg::PassForm::Fragment, [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
            if (depthOnly) {
                builder.sideEffect();
            } else {
                if (!map.valid()) {
                    map = builder.create("shadow-map", shadowMapDesc(projection, size));
                }
                VkClearColorValue far{};
                far.float32[0] = scene::kNoOccluder;
                map = builder.writeColor(map, 0, fg::LoadOp::Clear, far, 0, face);
            }
            const std::string depthName = depthOnly ? name + " depth"
                                          : projection.faces == 6
                                              ? fmt::format("shadow-depth {}", kFaceNames[face])
                                              : "shadow-depth";
            const fg::ImageHandle depth = builder.create(
                depthName, {.width = size, .height = size, .format = VK_FORMAT_D32_SFLOAT});
            (void)builder.writeDepth(depth, fg::LoadOp::Clear, 1.0f);

            const ShadowParams params{
                projection.viewProjection[face], glm::vec4(glm::vec3(projection.origin), 0.0f),
                glm::vec4(glm::vec3(projection.forward),
                          projection.type == scene::LightType::Directional ? 1.0f : 0.0f)};
            return [&resources, params, depthOnly](fg::PassContext& ctx) {
                if (resources.geometry == nullptr || !resources.geometry->hasGeometry()) {
                    return;
                }
                const GpuScene& gpu = *resources.geometry;
                const vk::Pipeline& pipeline =
                    resources.pipelines.graphics(pipelineDesc(depthOnly));
                VkCommandBuffer cmd = ctx.commandBuffer();
                // No descriptors: the light's view is the push constants (ShadowParams).
                pipeline.bind(cmd);
                pipeline.pushConstants(cmd, params);
                const VkBuffer vertices = gpu.vertexBuffer();
                const VkDeviceSize offset = 0;
                vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
                // One draw of every triangle, in the scene's order: the batching is the camera
                // pass's (this pass has no per-material state).
                vkCmdBindIndexBuffer(cmd, gpu.indexBuffer(DrawBatching::PerNode), 0,
                                     VK_INDEX_TYPE_UINT32);
                vkCmdDrawIndexed(cmd, gpu.indexCount(), 1, 0, 0, 0);
            };
        });
    }
    return map;
}

}  // namespace

fg::ImageHandle addShadowMapPasses(fg::FrameGraph& graph, const PassResources& resources,
                                   const scene::LightProjection& projection, uint32_t size,
                                   fg::ImageHandle target) {
    return addLightPasses(graph, resources, projection, size, target, false);
}

void addDepthOnlyLightPasses(fg::FrameGraph& graph, const PassResources& resources,
                             const scene::LightProjection& projection, uint32_t size) {
    (void)addLightPasses(graph, resources, projection, size, {}, true);
}

}  // namespace vs::passes
