#include "passes/raymarch/raymarch_pass.hpp"

#include <fmt/format.h>

#include "vk/pipeline.hpp"

namespace vs::passes {

namespace {

constexpr uint32_t kGroupSize = 8;

std::vector<vk::Binding> bindings(VkShaderStageFlags stage, bool compute) {
    std::vector<vk::Binding> list{{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, stage},
                                  {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stage},
                                  {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stage},
                                  {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stage}};
    if (compute) {
        list.push_back({4, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, stage});
    }
    return list;
}

}  // namespace

fg::ImageHandle addRaymarchPass(fg::FrameGraph& graph, const PassResources& resources,
                                uint32_t width, uint32_t height, fg::PassForm form,
                                fg::ImageHandle surfaceDistance, fg::ImageHandle shadowMap,
                                fg::ImageHandle target) {
    fg::ImageHandle out;
    const bool compute = form == fg::PassForm::Compute;
    graph.addPass("raymarch", form, [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
        const fg::ImageHandle scatter =
            target.valid() ? target : builder.create("scatter", {.width = width, .height = height});
        const fg::Access& sampled =
            compute ? fg::access::kSampledCompute : fg::access::kSampledFragment;
        builder.read(surfaceDistance, sampled);
        if (shadowMap.valid()) {
            builder.read(shadowMap, sampled);
        }
        out = compute ? builder.write(scatter, fg::access::kStorageWriteCompute)
                      : builder.writeColor(scatter, 0);
        const ShadowVariant variant = shadowVariantFor(resources);
        const std::string shader = fmt::format("raymarch/raymarch_{}.{}", shaderSuffix(variant),
                                               compute ? "comp" : "frag");
        return [&resources, shader, compute, variant, surfaceDistance, shadowMap, scatter, width,
                height](fg::PassContext& ctx) {
            VkCommandBuffer cmd = ctx.commandBuffer();
            vk::DescriptorWrites writes;
            writes.uniformBuffer(0, resources.frameUniforms, 0, resources.frameUniformBytes);
            if (shadowMap.valid()) {
                writes.sampled(1, ctx.image(shadowMap).view, resources.nearest);
            }
            if (variant == ShadowVariant::Map2DTextured) {
                writes.sampled(2, resources.lightTexture, resources.linear);
            }
            writes.sampled(3, ctx.image(surfaceDistance).view, resources.nearest);
            if (compute) {
                writes.storageImage(4, ctx.image(scatter).view);
                const vk::Pipeline& pipeline = resources.pipelines.compute(
                    {.shader = shader, .bindings = bindings(VK_SHADER_STAGE_COMPUTE_BIT, true)});
                pipeline.bind(cmd);
                pipeline.push(cmd, writes);
                vkCmdDispatch(cmd, (width + kGroupSize - 1) / kGroupSize,
                              (height + kGroupSize - 1) / kGroupSize, 1);
                return;
            }
            const vk::Pipeline& pipeline = resources.pipelines.graphics(
                {.fragmentShader = shader,
                 .colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT},
                 .bindings = bindings(VK_SHADER_STAGE_FRAGMENT_BIT, false)});
            pipeline.bind(cmd);
            pipeline.push(cmd, writes);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        };
    });
    return out;
}

}  // namespace vs::passes
