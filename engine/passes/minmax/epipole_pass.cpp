// "epipole march": the pixels near the epipole, ray-marched into the scatter image the walk
// wrote (shaders/minmax/epipole.glsl): the fragment form discards every other pixel, the
// compute form stores only the marched ones.
#include <fmt/format.h>

#include "passes/minmax/minmax_pass_list.hpp"

namespace vs::passes::minmax_pass {

fg::ImageHandle addEpipoleMarch(fg::FrameGraph& graph, const Env& env,
                                fg::ImageHandle surfaceDistance, fg::ImageHandle shadowMap,
                                fg::ImageHandle scatter, fg::PassForm form) {
    fg::ImageHandle out;
    graph.addPass("epipole march", form, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        const fg::Access& sampled = sampledIn(form);
        b.read(surfaceDistance, sampled);
        if (shadowMap.valid()) {
            b.read(shadowMap, sampled);
        }
        // Continues the walk's image: the pixels not marched keep its values.
        out = form == fg::PassForm::Compute ? b.write(scatter, fg::access::kStorageWriteCompute)
                                            : b.writeColor(scatter, 0, fg::LoadOp::Load);
        const std::string shader = shaderFor(
            fmt::format("epipole_{}", shaderSuffix(shadowVariantFor(env.resources))), form);
        const uint32_t width = env.minmax.frame().setup.width;
        const uint32_t height = env.minmax.frame().setup.height;
        return [env, shader, form, surfaceDistance, shadowMap, scatter, width,
                height](fg::PassContext& ctx) {
            const vk::Pipeline& pipeline = pipelineFor(env, shader, form);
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
            writes.cover(ctx.commandBuffer(), width, height);
        };
    });
    return out;
}

}  // namespace vs::passes::minmax_pass
