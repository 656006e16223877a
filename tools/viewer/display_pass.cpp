#include "viewer/display_pass.hpp"

#include "vk/pipeline.hpp"

namespace vs::viewer {

namespace {
// Mirrors the push constants of shaders/viewer/display.frag.glsl.
struct DisplayParams {
    float size[2];
    float exposure;
    float aov;
    float encode;
};
}  // namespace

fg::ImageHandle addDisplayPass(fg::FrameGraph& graph, const passes::PassResources& resources,
                               const std::string& name, const DisplayInputs& inputs, DisplayAov aov,
                               float exposure, bool encode, fg::ImageHandle target) {
    fg::ImageHandle out;
    graph.addPass(name, fg::PassForm::Fragment, [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
        builder.read(inputs.surfaceRadiance, fg::access::kSampledFragment);
        builder.read(inputs.scatter, fg::access::kSampledFragment);
        builder.read(inputs.transmittance, fg::access::kSampledFragment);
        out = builder.writeColor(target, 0);
        return [&resources, inputs, aov, exposure, encode, target](fg::PassContext& ctx) {
            const fg::ImageDesc& desc = ctx.image(target).desc;
            const DisplayParams params{{float(desc.width), float(desc.height)},
                                       exposure,
                                       float(static_cast<int>(aov)),
                                       encode ? 1.0f : 0.0f};
            const vk::Pipeline& pipeline =
                resources.pipelines.graphics({.fragmentShader = "viewer/display.frag",
                                              .colorFormats = {desc.format},
                                              .bindings = {{0}, {1}, {2}},
                                              .pushConstantBytes = sizeof(DisplayParams)});
            vk::DescriptorWrites writes;
            writes.sampled(0, ctx.image(inputs.surfaceRadiance).view, resources.nearest);
            writes.sampled(1, ctx.image(inputs.scatter).view, resources.nearest);
            writes.sampled(2, ctx.image(inputs.transmittance).view, resources.nearest);
            VkCommandBuffer cmd = ctx.commandBuffer();
            pipeline.bind(cmd);
            pipeline.push(cmd, writes);
            pipeline.pushConstants(cmd, params);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        };
    });
    return out;
}

}  // namespace vs::viewer
