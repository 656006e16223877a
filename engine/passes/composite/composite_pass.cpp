#include "passes/composite/composite_pass.hpp"

#include "vk/pipeline.hpp"

namespace vs::passes {

CompositeOutputs addCompositePass(fg::FrameGraph& graph, const PassResources& resources,
                                  uint32_t width, uint32_t height, fg::ImageHandle surface,
                                  fg::ImageHandle surfaceDistance, fg::ImageHandle scatter,
                                  const CompositeTargets& targets) {
    CompositeOutputs out;
    graph.addPass(
        "composite", fg::PassForm::Fragment, [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
            const fg::ImageHandle finalImage =
                targets.finalRadiance.valid()
                    ? targets.finalRadiance
                    : builder.create("final", {.width = width, .height = height});
            const fg::ImageHandle transmittance =
                targets.transmittance.valid()
                    ? targets.transmittance
                    : builder.create("transmittance", {.width = width, .height = height});
            builder.read(surface, fg::access::kSampledFragment);
            builder.read(surfaceDistance, fg::access::kSampledFragment);
            if (scatter.valid()) {
                builder.read(scatter, fg::access::kSampledFragment);
            }
            out.finalRadiance = builder.writeColor(finalImage, 0);
            out.transmittance = builder.writeColor(transmittance, 1);
            return [&resources, surface, surfaceDistance, scatter](fg::PassContext& ctx) {
                const vk::Pipeline& pipeline = resources.pipelines.graphics(
                    {.fragmentShader = scatter.valid() ? "composite/composite.frag"
                                       : resources.scene.medium
                                           ? "composite/composite_no_scatter.frag"
                                           : "composite/composite_no_medium.frag",
                     .colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT,
                                      VK_FORMAT_R32G32B32A32_SFLOAT}});
                vk::ShaderWrites writes(pipeline);
                writes.uniformBuffer("frame", resources.frameUniforms, 0,
                                     resources.frameUniformBytes);
                writes.sampled("surfaceRadiance", ctx.image(surface).view, resources.nearest);
                writes.sampled("surfaceDistanceMap", ctx.image(surfaceDistance).view,
                               resources.nearest);
                if (scatter.valid()) {
                    writes.sampled("scatterRadiance", ctx.image(scatter).view, resources.nearest);
                }
                VkCommandBuffer cmd = ctx.commandBuffer();
                writes.bindAndPush(cmd);
                vkCmdDraw(cmd, 3, 1, 0, 0);
            };
        });
    return out;
}

}  // namespace vs::passes
