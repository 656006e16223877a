#include "passes/raymarch/raymarch_pass.hpp"

#include <fmt/format.h>

#include "vk/pipeline.hpp"

namespace vs::passes {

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
            const vk::Pipeline& pipeline =
                compute ? resources.pipelines.compute({.shader = shader})
                        : resources.pipelines.graphics(
                              {.fragmentShader = shader,
                               .colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT}});
            vk::ShaderWrites writes(pipeline);  // by the GLSL's names (the SPIR-V's bindings)
            writes.uniformBuffer("frame", resources.frameUniforms, 0, resources.frameUniformBytes);
            if (shadowMap.valid()) {
                writes.sampled("shadowMap", ctx.image(shadowMap).view, resources.nearest);
            }
            if (variant == ShadowVariant::Map2DTextured) {
                writes.sampled("lightTexture", resources.lightTexture, resources.linear);
            }
            writes.sampled("surfaceDistanceMap", ctx.image(surfaceDistance).view,
                           resources.nearest);
            writes.storageImage("scatterImage", ctx.image(scatter).view);  // compute form
            writes.cover(cmd, width, height);
        };
    });
    return out;
}

}  // namespace vs::passes
