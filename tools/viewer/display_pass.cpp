#include "viewer/display_pass.hpp"

#include "vk/pipeline.hpp"
#include "vk/std140_fields.hpp"

#include "../../shaders/viewer/display_params.glsl.h"

namespace vs::viewer {

namespace {
// The fields: shaders/viewer/display_params.glsl.h.
struct DisplayParams {
    VS_STD140_FIELDS(VS_DISPLAY_PARAMS)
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
            const DisplayParams params{.size = {float(desc.width), float(desc.height)},
                                       .exposure = exposure,
                                       .aov = float(static_cast<int>(aov)),
                                       .encode = encode ? 1.0f : 0.0f};
            const vk::Pipeline& pipeline =
                resources.pipelines.graphics({.fragmentShader = "viewer/display.frag",
                                              .colorFormats = {desc.format},
                                              .pushConstantBytes = sizeof(DisplayParams)});
            vk::ShaderWrites writes(pipeline);
            writes.sampled("surfaceRadiance", ctx.image(inputs.surfaceRadiance).view,
                           resources.nearest);
            writes.sampled("scatterRadiance", ctx.image(inputs.scatter).view, resources.nearest);
            writes.sampled("transmittance", ctx.image(inputs.transmittance).view,
                           resources.nearest);
            VkCommandBuffer cmd = ctx.commandBuffer();
            writes.bindAndPush(cmd);
            pipeline.pushConstants(cmd, params);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        };
    });
    return out;
}

}  // namespace vs::viewer
