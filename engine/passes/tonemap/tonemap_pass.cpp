#include "passes/tonemap/tonemap_pass.hpp"

#include "vk/pipeline.hpp"

namespace vs::passes {

namespace {
// Mirrors shaders/tonemap/tonemap.frag.glsl.
struct ToneParams {
    float size[2];
    float exposure;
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
            const ToneParams params{{float(width), float(height)}, exposure};
            return [&resources, radiance, params](fg::PassContext& ctx) {
                const vk::Pipeline& pipeline =
                    resources.pipelines.graphics({.fragmentShader = "tonemap/tonemap.frag",
                                                  .colorFormats = {VK_FORMAT_R8G8B8A8_UNORM},
                                                  .bindings = {{0}},
                                                  .pushConstantBytes = sizeof(ToneParams)});
                vk::DescriptorWrites writes;
                writes.sampled(0, ctx.image(radiance).view, resources.nearest);
                VkCommandBuffer cmd = ctx.commandBuffer();
                pipeline.bind(cmd);
                pipeline.push(cmd, writes);
                pipeline.pushConstants(cmd, params);
                vkCmdDraw(cmd, 3, 1, 0, 0);
            };
        });
    return out;
}

}  // namespace vs::passes
