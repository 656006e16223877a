// A spot light's per-row prefix sums of Gamma_i T (algorithm.md 8). Fragment form: "prefix
// init" (the terms, prefix_init.frag) and "prefix step s" passes of radix kPrefixRadix
// (prefix_step.frag). Compute form: "prefix sums", one dispatch, a workgroup scan a row
// (prefix_sums.comp). Both write the same table; the terms are minmax/prefix_term.glsl.
#include <fmt/format.h>

#include "passes/minmax/minmax_pass_list.hpp"
#include "passes/minmax/minmax_passes.hpp"
#include "passes/minmax/minmax_push_constants.hpp"

namespace vs::passes::minmax_pass {

fg::ImageHandle addPrefixSums(fg::FrameGraph& graph, const Env& env, fg::ImageHandle t,
                              fg::ImageHandle gammaColumn, fg::PassForm form) {
    const MinmaxCpuFrame& state = env.minmax.frame();
    const GpuTables& g = *state.gpuTables();
    const uint32_t columns = state.setup.columns;
    const uint32_t slices = state.setup.slices;
    // Texel x holds P at column edge min(x * stride, columns).
    const uint32_t coarse = (columns + state.prefixStride - 1) / state.prefixStride;
    const fg::ImageDesc desc{.width = coarse + 1, .height = slices * g.sumChannels * g.groups};
    const fg::Access& sampled = sampledIn(form);
    fg::ImageHandle prefix;
    if (form == fg::PassForm::Compute) {
        graph.addPass("prefix sums", form, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
            b.read(t, sampled);
            b.read(gammaColumn, sampled);
            const fg::ImageHandle image = b.create("prefix-sums", desc);
            prefix = b.write(image, kStorageReadWriteCompute);
            const uint32_t rows = desc.height;
            return [env, t, gammaColumn, image, rows](fg::PassContext& ctx) {
                const vk::Pipeline& pipeline =
                    env.resources.pipelines.compute({.shader = "minmax/prefix_sums.comp"});
                vk::ShaderWrites writes(pipeline);
                writeUniforms(writes, env);
                writes.sampled("lightFactor", ctx.image(t).view, env.resources.nearest);
                writes.sampled("gammaColumn", ctx.image(gammaColumn).view, env.resources.nearest);
                writes.storageImage("prefixImage", ctx.image(image).view);
                writes.bindAndPush(ctx.commandBuffer());
                vkCmdDispatch(ctx.commandBuffer(), rows, 1, 1);  // a workgroup a row
            };
        });
        return prefix;
    }
    graph.addPass("prefix init", form, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        b.read(t, sampled);
        b.read(gammaColumn, sampled);
        prefix = b.writeColor(b.create("prefix-0", desc), 0);
        return [env, t, gammaColumn](fg::PassContext& ctx) {
            const vk::Pipeline& pipeline =
                pipelineFor(env, "minmax/prefix_init.frag", fg::PassForm::Fragment);
            vk::ShaderWrites writes(pipeline);
            writeUniforms(writes, env);
            writes.sampled("lightFactor", ctx.image(t).view, env.resources.nearest);
            writes.sampled("gammaColumn", ctx.image(gammaColumn).view, env.resources.nearest);
            writes.bindAndPush(ctx.commandBuffer());
            vkCmdDraw(ctx.commandBuffer(), 3, 1, 0, 0);
        };
    });
    // Texel 0 is 0, so `coarse` texels to the left of texel `coarse` is everything.
    uint32_t step = 0;
    for (uint32_t reach = 1; reach < coarse; reach *= kPrefixRadix, ++step) {
        graph.addPass(
            fmt::format("prefix step {}", step), form, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
                const fg::ImageHandle source = prefix;
                b.read(source, sampled);
                prefix = b.writeColor(b.create(fmt::format("prefix-{}", step + 1), desc), 0);
                const PrefixStepParams size{.size = glm::vec4(float(desc.width), float(desc.height),
                                                              float(reach), float(kPrefixRadix))};
                return [env, source, size](fg::PassContext& ctx) {
                    const vk::Pipeline& pipeline = env.resources.pipelines.graphics(
                        {.fragmentShader = "minmax/prefix_step.frag",
                         .colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT},
                         .pushConstantBytes = sizeof(PrefixStepParams)});
                    vk::ShaderWrites writes(pipeline);
                    writes.sampled("partial", ctx.image(source).view, env.resources.nearest);
                    writes.bindAndPush(ctx.commandBuffer());
                    pipeline.pushConstants(ctx.commandBuffer(), size);
                    vkCmdDraw(ctx.commandBuffer(), 3, 1, 0, 0);
                };
            });
    }
    return prefix;
}

}  // namespace vs::passes::minmax_pass
