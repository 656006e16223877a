#include "passes/composite/composite_pass.hpp"

#include "core/error.hpp"
#include "vk/pipeline.hpp"

namespace vs::passes {

namespace {

const char* shaderFor(CompositeOutput output, bool medium, bool scatter) {
    if (output == CompositeOutput::Transmittance) {
        return "composite/composite_transmittance.frag";
    }
    return scatter  ? "composite/composite.frag"
           : medium ? "composite/composite_no_scatter.frag"
                    : "composite/composite_no_medium.frag";
}

}  // namespace

fg::ImageHandle addCompositePass(fg::FrameGraph& graph, const PassResources& resources,
                                 uint32_t width, uint32_t height, fg::ImageHandle surface,
                                 fg::ImageHandle surfaceDistance, fg::ImageHandle scatter,
                                 CompositeOutput output, fg::ImageHandle target) {
    const bool transmittance = output == CompositeOutput::Transmittance;
    if (transmittance && !resources.scene.medium) {
        throw Error(
            "composite: the transmittance of a scene without a medium is 1 everywhere; there is "
            "no pass to run");
    }
    fg::ImageHandle written;
    graph.addPass(
        "composite", fg::PassForm::Fragment, [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
            const fg::ImageHandle image =
                target.valid() ? target
                               : builder.create(transmittance ? "transmittance" : "final",
                                                {.width = width, .height = height});
            const bool readsScatter = !transmittance && scatter.valid();
            if (!transmittance) {
                builder.read(surface, fg::access::kSampledFragment);
            }
            builder.read(surfaceDistance, fg::access::kSampledFragment);
            if (readsScatter) {
                builder.read(scatter, fg::access::kSampledFragment);
            }
            written = builder.writeColor(image, 0);
            const char* shader =
                shaderFor(output, resources.scene.medium.has_value(), readsScatter);
            return [&resources, surface, surfaceDistance,
                    scatter = readsScatter ? scatter : fg::ImageHandle{}, transmittance,
                    shader](fg::PassContext& ctx) {
                const vk::Pipeline& pipeline = resources.pipelines.graphics(
                    {.fragmentShader = shader, .colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT}});
                vk::ShaderWrites writes(pipeline);
                writes.uniformBuffer("frame", resources.frameUniforms, 0,
                                     resources.frameUniformBytes);
                if (!transmittance) {
                    writes.sampled("surfaceRadiance", ctx.image(surface).view, resources.nearest);
                }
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
    return written;
}

}  // namespace vs::passes
