// "epipole march": the pixels near the epipole, ray-marched into the scatter image the walk
// wrote (shaders/minmax/epipole.glsl), over the rectangle that holds them
// (MinmaxCpuFrame::epipoleRect). The compute form stores only the marched ones; the fragment
// form runs under the depth test of a pixel mask that "epipole mask" marks first
// (epipole_mask.frag), both within a scissor of the rectangle.
#include <fmt/format.h>

#include "passes/minmax/minmax_pass_list.hpp"

namespace vs::passes::minmax_pass {

namespace {

/// Restricts a fragment pass to `r`.
void scissorTo(VkCommandBuffer cmd, const minmax::PixelRect& r) {
    const VkRect2D scissor{{int32_t(r.x0), int32_t(r.y0)}, {r.width(), r.height()}};
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

/// "epipole mask": the fragment form's pixel mask of the marched pixels.
fg::ImageHandle addEpipoleMask(fg::FrameGraph& graph, const Env& env, uint32_t width,
                               uint32_t height) {
    fg::ImageHandle mask;
    graph.addPass("epipole mask", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        const fg::ImageHandle created = b.create(
            "epipole-mask", {.width = width, .height = height, .format = kPixelMaskFormat});
        mask = b.writeDepth(created, fg::LoadOp::DontCare);  // every pixel marked
        return [env](fg::PassContext& ctx) {
            vk::ShaderWrites writes(
                maskedPipelineFor(env, "minmax/epipole_mask.frag", PixelMaskUse::Mark, {}));
            writeUniforms(writes, env);
            writes.bindAndPush(ctx.commandBuffer());
            scissorTo(ctx.commandBuffer(), env.minmax.frame().epipoleRect());
            vkCmdDraw(ctx.commandBuffer(), 3, 1, 0, 0);
        };
    });
    return mask;
}

}  // namespace

fg::ImageHandle addEpipoleMarch(fg::FrameGraph& graph, const Env& env,
                                fg::ImageHandle surfaceDistance, fg::ImageHandle shadowMap,
                                fg::ImageHandle scatter, fg::PassForm form) {
    const uint32_t width = env.minmax.frame().setup.width;
    const uint32_t height = env.minmax.frame().setup.height;
    const bool fragment = form == fg::PassForm::Fragment;
    const fg::ImageHandle mask =
        fragment ? addEpipoleMask(graph, env, width, height) : fg::ImageHandle{};
    fg::ImageHandle out;
    graph.addPass("epipole march", form, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        const fg::Access& sampled = sampledIn(form);
        b.read(surfaceDistance, sampled);
        if (shadowMap.valid()) {
            b.read(shadowMap, sampled);
        }
        // Continues the walk's image: the pixels not marched keep its values.
        out = fragment ? b.writeColor(scatter, 0, fg::LoadOp::Load)
                       : b.write(scatter, fg::access::kStorageWriteCompute);
        if (fragment) {
            (void)b.writeDepth(mask, fg::LoadOp::Load);  // tested, not written
        }
        const std::string shader = shaderFor(
            fmt::format("epipole_{}", shaderSuffix(shadowVariantFor(env.resources))), form);
        return [env, shader, form, fragment, surfaceDistance, shadowMap,
                scatter](fg::PassContext& ctx) {
            const vk::Pipeline& pipeline = fragment
                                               ? maskedPipelineFor(env, shader, PixelMaskUse::Test)
                                               : pipelineFor(env, shader, form);
            vk::ShaderWrites writes(pipeline);
            writeUniforms(writes, env);
            if (shadowMap.valid()) {
                writes.sampled("shadowMap", ctx.image(shadowMap).view, env.resources.nearest);
            }
            if (env.resources.lightTexture != VK_NULL_HANDLE) {
                writes.sampled("lightTexture", env.resources.lightTexture, env.resources.linear);
            }
            writes.sampled("surfaceDistanceMap", ctx.image(surfaceDistance).view,
                           env.resources.nearest);
            writes.storageImage("scatterImage", ctx.image(scatter).view);  // compute form
            const minmax::PixelRect rect = env.minmax.frame().epipoleRect();
            if (fragment) {
                scissorTo(ctx.commandBuffer(), rect);
            }
            writes.cover(ctx.commandBuffer(), rect.width(), rect.height());
        };
    });
    return out;
}

}  // namespace vs::passes::minmax_pass
