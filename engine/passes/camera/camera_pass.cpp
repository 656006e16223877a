#include "passes/camera/camera_pass.hpp"

#include <fmt/format.h>

#include "passes/gpu_scene.hpp"
#include "vk/pipeline.hpp"

namespace vs::passes {

namespace {

vk::GraphicsPipelineDesc pipelineDesc(ShadowVariant variant) {
    const VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
    return {.vertexShader = "camera/surface.vert",
            .fragmentShader = fmt::format("camera/surface_{}.frag", shaderSuffix(variant)),
            .colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32_SFLOAT},
            .depthFormat = VK_FORMAT_D32_SFLOAT,
            .vertexInput = {sizeof(scene::Vertex),
                            {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
                             {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)},
                             {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv)}}},
            .depthTest = true,
            .depthWrite = true,
            .bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                          VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                         {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment},
                         {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment},
                         {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment}},
            .pushConstantBytes = sizeof(glm::vec4)};
}

}  // namespace

CameraOutputs addCameraPass(fg::FrameGraph& graph, const PassResources& resources, uint32_t width,
                            uint32_t height, fg::ImageHandle shadowMap,
                            const CameraOutputs& targets) {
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
        const fg::ImageHandle depth = builder.create(
            "camera-depth", {.width = width, .height = height, .format = VK_FORMAT_D32_SFLOAT});
        out.surfaceRadiance = builder.writeColor(radiance, 0, fg::LoadOp::Clear);
        out.surfaceDistance = builder.writeColor(distance, 1, fg::LoadOp::Clear);
        (void)builder.writeDepth(depth, fg::LoadOp::Clear, 1.0f);
        if (shadowMap.valid()) {
            builder.read(shadowMap, fg::access::kSampledFragment);
        }
        const ShadowVariant variant = shadowVariantFor(resources);
        return [&resources, shadowMap, variant](fg::PassContext& ctx) {
            if (resources.geometry == nullptr || !resources.geometry->hasGeometry()) {
                return;  // the clears are the whole image: sky everywhere
            }
            const vk::Pipeline& pipeline = resources.pipelines.graphics(pipelineDesc(variant));
            VkCommandBuffer cmd = ctx.commandBuffer();
            const GpuScene& gpu = *resources.geometry;
            pipeline.bind(cmd);
            const VkBuffer vertices = gpu.vertexBuffer();
            const VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
            vkCmdBindIndexBuffer(cmd, gpu.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
            const scene::Scene& scene = gpu.scene();
            for (const scene::DrawRange& draw : scene.draws) {
                vk::DescriptorWrites writes;
                writes.uniformBuffer(0, resources.frameUniforms, 0, resources.frameUniformBytes);
                if (shadowMap.valid()) {
                    writes.sampled(1, ctx.image(shadowMap).view, resources.nearest);
                }
                if (variant == ShadowVariant::Map2DTextured) {
                    writes.sampled(2, resources.lightTexture, resources.linear);
                }
                writes.sampled(3, gpu.materialTexture(draw.material), resources.linear);
                pipeline.push(cmd, writes);
                pipeline.pushConstants(cmd, scene.materials.at(draw.material).baseColor);
                vkCmdDrawIndexed(cmd, draw.indexCount, 1, draw.firstIndex, 0, 0);
            }
        };
    });
    return out;
}

}  // namespace vs::passes
