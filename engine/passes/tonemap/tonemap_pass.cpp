#include "passes/tonemap/tonemap_pass.hpp"

#include "vk/pipeline.hpp"
#include "vk/std140_fields.hpp"

#include "../../../shaders/tonemap/tone_params.glsl.h"

namespace vs::passes {

namespace {
// The fields: shaders/tonemap/tone_params.glsl.h.
struct ToneParams {
    VS_STD140_FIELDS(VS_TONE_PARAMS)
};
}  // namespace

fg::ImageHandle addTonemapPass(fg::FrameGraph& graph, const PassResources& resources,
                               uint32_t width, uint32_t height, fg::ImageHandle radiance,
                               float exposure, fg::ImageHandle target) {
    fg::ImageHandle out;
    graph.addPass(
        "tonemap", fg::PassForm::Fragment, [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
            const fg::ImageHandle display =
                target.valid()
                    ? target
                    : builder.create(
                          "display",
                          {.width = width, .height = height, .format = VK_FORMAT_R8G8B8A8_UNORM});
            builder.read(radiance, fg::access::kSampledFragment);
            out = builder.writeColor(display, 0);
            const ToneParams params{.size = {float(width), float(height)}, .exposure = exposure};
            return [&resources, radiance, params](fg::PassContext& ctx) {
                const vk::Pipeline& pipeline =
                    resources.pipelines.graphics({.fragmentShader = "tonemap/tonemap.frag",
                                                  .colorFormats = {VK_FORMAT_R8G8B8A8_UNORM},
                                                  .pushConstantBytes = sizeof(ToneParams)});
                vk::ShaderWrites writes(pipeline);
                writes.sampled("radiance", ctx.image(radiance).view, resources.nearest);
                VkCommandBuffer cmd = ctx.commandBuffer();
                writes.bindAndPush(cmd);
                pipeline.pushConstants(cmd, params);
                vkCmdDraw(cmd, 3, 1, 0, 0);
            };
        });
    return out;
}

}  // namespace vs::passes
