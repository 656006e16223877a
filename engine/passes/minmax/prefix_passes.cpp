// A spot light's per-row prefix sums of Gamma_i T (algorithm.md 8). Fragment form: "prefix
// init" (the terms, prefix_init.frag), then sums in blocks of kPrefixBlock texels: "prefix
// block sums" (each block's total, prefix_block_sums.frag), "prefix block step s" (radix
// kPrefixRadix log steps over those totals, prefix_step.frag) and "prefix within blocks" (the
// blocks before a texel plus its own block's terms, prefix_within_blocks.frag). Compute form:
// "prefix sums", one dispatch, a workgroup scan a row (prefix_sums.comp). Both write the same
// table; the terms are minmax/prefix_term.glsl.
#include <fmt/format.h>

#include "passes/minmax/minmax_pass_list.hpp"
#include "passes/minmax/minmax_passes.hpp"
#include "passes/minmax/minmax_push_constants.hpp"

namespace vs::passes::minmax_pass {

namespace {

static_assert(kPrefixBlock <= VS_PREFIX_MAX_BLOCK, "the block shaders' loop bound");

constexpr VkFormat kTableFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

fg::ImageHandle addComputeSums(fg::FrameGraph& graph, const Env& env, fg::ImageHandle t,
                               fg::ImageHandle gammaColumn, const fg::ImageDesc& desc) {
    fg::ImageHandle prefix;
    graph.addPass("prefix sums", fg::PassForm::Compute, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        const fg::Access& sampled = sampledIn(fg::PassForm::Compute);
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

fg::ImageHandle addTerms(fg::FrameGraph& graph, const Env& env, fg::ImageHandle t,
                         fg::ImageHandle gammaColumn, const fg::ImageDesc& desc) {
    fg::ImageHandle terms;
    graph.addPass("prefix init", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        const fg::Access& sampled = sampledIn(fg::PassForm::Fragment);
        b.read(t, sampled);
        b.read(gammaColumn, sampled);
        terms = b.writeColor(b.create("prefix-terms", desc), 0);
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
    return terms;
}

/// A full-screen pass of `shader` that reads `inputs` (by binding name) and writes a new image
/// `output` of `desc`, with the push constants `params`.
template <typename Params>
fg::ImageHandle addTablePass(fg::FrameGraph& graph, const Env& env, const std::string& name,
                             const char* shader,
                             const std::vector<std::pair<const char*, fg::ImageHandle>>& inputs,
                             const std::string& output, const fg::ImageDesc& desc,
                             const Params& params) {
    fg::ImageHandle written;
    graph.addPass(name, fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        for (const auto& [binding, image] : inputs) {
            b.read(image, sampledIn(fg::PassForm::Fragment));
        }
        written = b.writeColor(b.create(output, desc), 0);
        return [env, shader, inputs, params](fg::PassContext& ctx) {
            const vk::Pipeline& pipeline =
                env.resources.pipelines.graphics({.fragmentShader = shader,
                                                  .colorFormats = {kTableFormat},
                                                  .pushConstantBytes = sizeof(Params)});
            vk::ShaderWrites writes(pipeline);
            for (const auto& [binding, image] : inputs) {
                writes.sampled(binding, ctx.image(image).view, env.resources.nearest);
            }
            writes.bindAndPush(ctx.commandBuffer());
            pipeline.pushConstants(ctx.commandBuffer(), params);
            vkCmdDraw(ctx.commandBuffer(), 3, 1, 0, 0);
        };
    });
    return written;
}

}  // namespace

fg::ImageHandle addPrefixSums(fg::FrameGraph& graph, const Env& env, fg::ImageHandle t,
                              fg::ImageHandle gammaColumn, fg::PassForm form) {
    const MinmaxCpuFrame& state = env.minmax.frame();
    const GpuTables& g = *state.gpuTables();
    // Texel x holds P at column edge min(x * stride, columns).
    const uint32_t coarse = (state.setup.columns + state.prefixStride - 1) / state.prefixStride;
    const fg::ImageDesc desc{.width = coarse + 1,
                             .height = state.setup.slices * g.sumChannels * g.groups,
                             .format = kTableFormat};
    if (form == fg::PassForm::Compute) {
        return addComputeSums(graph, env, t, gammaColumn, desc);
    }
    const fg::ImageHandle terms = addTerms(graph, env, t, gammaColumn, desc);
    const fg::ImageDesc blockDesc{.width = (desc.width + kPrefixBlock - 1) / kPrefixBlock,
                                  .height = desc.height,
                                  .format = kTableFormat};
    const PrefixBlockParams blocks{.size = glm::vec4(float(desc.width), float(desc.height),
                                                     float(kPrefixBlock), float(blockDesc.width))};
    fg::ImageHandle blockSums =
        addTablePass(graph, env, "prefix block sums", "minmax/prefix_block_sums.frag",
                     {{"terms", terms}}, "prefix-blocks-0", blockDesc, blocks);
    // The blocks' inclusive sums: after the steps whose reach is below the table's width each
    // texel holds itself and every block to its left.
    uint32_t step = 0;
    for (uint32_t reach = 1; reach < blockDesc.width; reach *= kPrefixRadix, ++step) {
        const PrefixStepParams params{.size =
                                          glm::vec4(float(blockDesc.width), float(blockDesc.height),
                                                    float(reach), float(kPrefixRadix))};
        blockSums = addTablePass(graph, env, fmt::format("prefix block step {}", step),
                                 "minmax/prefix_step.frag", {{"partial", blockSums}},
                                 fmt::format("prefix-blocks-{}", step + 1), blockDesc, params);
    }
    return addTablePass(graph, env, "prefix within blocks", "minmax/prefix_within_blocks.frag",
                        {{"terms", terms}, {"blockSums", blockSums}}, "prefix-sums", desc, blocks);
}

}  // namespace vs::passes::minmax_pass
