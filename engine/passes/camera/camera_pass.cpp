#include "passes/camera/camera_pass.hpp"

#include <fmt/format.h>

#include "passes/gpu_scene.hpp"
#include "vk/pipeline.hpp"
#include "vk/std140_fields.hpp"

#include "../../../shaders/camera/material_params.glsl.h"

namespace vs::passes {

namespace {

// The fields: shaders/camera/material_params.glsl.h.
struct MaterialParams {
    VS_STD140_FIELDS(VS_MATERIAL_PARAMS)
};

}  // namespace

namespace {

constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

vk::GraphicsPipelineDesc pipelineDesc(ShadowVariant variant, bool afterPrepass) {
    return {.vertexShader = "camera/surface.vert",
            .fragmentShader = fmt::format("camera/surface_{}.frag", shaderSuffix(variant)),
            .colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32_SFLOAT},
            .depthFormat = kDepthFormat,
            .vertexInput = {sizeof(scene::Vertex),
                            {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
                             {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)},
                             {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv)}}},
            .depthTest = true,
            // After the pre-pass the depth buffer holds every pixel's nearest depth already:
            // LESS_OR_EQUAL passes that surface alone, and there is nothing left to write.
            .depthWrite = !afterPrepass,
            .pushConstantBytes = sizeof(glm::vec4)};
}

vk::GraphicsPipelineDesc depthOnlyDesc() {
    return {
        .vertexShader = "camera/depth_only.vert",
        .fragmentShader = "common/depth_only.frag",
        .depthFormat = kDepthFormat,
        .vertexInput = {sizeof(scene::Vertex),
                        {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)}}},
        .depthTest = true,
        .depthWrite = true};
}

void bindGeometry(VkCommandBuffer cmd, const GpuScene& gpu, DrawBatching batching) {
    const VkBuffer vertices = gpu.vertexBuffer();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(cmd, gpu.indexBuffer(batching), 0, VK_INDEX_TYPE_UINT32);
}

bool drawsGeometry(const PassResources& resources) {
    return resources.geometry != nullptr && resources.geometry->hasGeometry();
}

}  // namespace

fg::ImageHandle addCameraDepthPass(fg::FrameGraph& graph, const PassResources& resources,
                                   const std::string& name, uint32_t width, uint32_t height,
                                   bool keep) {
    fg::ImageHandle written;
    graph.addPass(name, fg::PassForm::Fragment, [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
        const fg::ImageHandle depth =
            builder.create(name == "camera depth" ? "camera-depth" : fmt::format("{} image", name),
                           {.width = width, .height = height, .format = kDepthFormat});
        written = builder.writeDepth(depth, fg::LoadOp::Clear, 1.0f);
        if (keep) {
            builder.sideEffect();
        }
        return [&resources](fg::PassContext& ctx) {
            if (!drawsGeometry(resources)) {
                return;
            }
            const vk::Pipeline& pipeline = resources.pipelines.graphics(depthOnlyDesc());
            VkCommandBuffer cmd = ctx.commandBuffer();
            const GpuScene& gpu = *resources.geometry;
            vk::ShaderWrites writes(pipeline);
            writes.uniformBuffer("frame", resources.frameUniforms, 0, resources.frameUniformBytes);
            writes.bindAndPush(cmd);
            bindGeometry(cmd, gpu, resources.geometrySettings.batching);
            vkCmdDrawIndexed(cmd, gpu.indexCount(), 1, 0, 0, 0);
        };
    });
    return written;
}

CameraOutputs addCameraPass(fg::FrameGraph& graph, const PassResources& resources, uint32_t width,
                            uint32_t height, fg::ImageHandle shadowMap,
                            const CameraOutputs& targets) {
    const bool prepass = resources.geometrySettings.depthPrepass && drawsGeometry(resources);
    const fg::ImageHandle prepassDepth =
        prepass ? addCameraDepthPass(graph, resources, "camera depth", width, height, false)
                : fg::ImageHandle{};
    CameraOutputs out;
    graph.addPass("camera", fg::PassForm::Fragment, [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
        const fg::ImageHandle radiance =
            targets.surfaceRadiance.valid()
                ? targets.surfaceRadiance
                : builder.create("surface-radiance", {.width = width, .height = height});
        const fg::ImageHandle distance =
            targets.surfaceDistance.valid()
                ? targets.surfaceDistance
                : builder.create(
                      "surface-distance",
                      {.width = width, .height = height, .format = VK_FORMAT_R32_SFLOAT});
        out.surfaceRadiance = builder.writeColor(radiance, 0, fg::LoadOp::Clear);
        out.surfaceDistance = builder.writeColor(distance, 1, fg::LoadOp::Clear);
        if (prepass) {
            (void)builder.writeDepth(prepassDepth, fg::LoadOp::Load);
        } else {
            const fg::ImageHandle depth = builder.create(
                "camera-depth", {.width = width, .height = height, .format = kDepthFormat});
            (void)builder.writeDepth(depth, fg::LoadOp::Clear, 1.0f);
        }
        if (shadowMap.valid()) {
            builder.read(shadowMap, fg::access::kSampledFragment);
        }
        const ShadowVariant variant = shadowVariantFor(resources);
        return [&resources, shadowMap, variant, prepass](fg::PassContext& ctx) {
            if (!drawsGeometry(resources)) {
                return;  // the clears are the whole image: sky everywhere
            }
            const DrawBatching batching = resources.geometrySettings.batching;
            const vk::Pipeline& pipeline =
                resources.pipelines.graphics(pipelineDesc(variant, prepass));
            VkCommandBuffer cmd = ctx.commandBuffer();
            const GpuScene& gpu = *resources.geometry;
            const scene::Scene& scene = gpu.scene();
            pipeline.bind(cmd);
            bindGeometry(cmd, gpu, batching);
            // Descriptors and the material's colour change with the material. Per node, as
            // the pass drew before the batching, they are pushed before every draw.
            std::optional<uint32_t> bound;
            for (const scene::DrawRange& draw : gpu.draws(batching)) {
                if (bound != draw.material || batching == DrawBatching::PerNode) {
                    vk::ShaderWrites writes(pipeline);
                    writes.uniformBuffer("frame", resources.frameUniforms, 0,
                                         resources.frameUniformBytes);
                    if (shadowMap.valid()) {
                        writes.sampled("shadowMap", ctx.image(shadowMap).view, resources.nearest);
                    }
                    if (variant == ShadowVariant::Map2DTextured) {
                        writes.sampled("lightTexture", resources.lightTexture, resources.linear);
                    }
                    writes.sampled("baseColorTexture", gpu.materialTexture(draw.material),
                                   resources.linear);
                    writes.push(cmd);
                    pipeline.pushConstants(
                        cmd,
                        MaterialParams{.baseColor = scene.materials.at(draw.material).baseColor});
                    bound = draw.material;
                }
                vkCmdDrawIndexed(cmd, draw.indexCount, 1, draw.firstIndex, 0, 0);
            }
        };
    });
    return out;
}

}  // namespace vs::passes
