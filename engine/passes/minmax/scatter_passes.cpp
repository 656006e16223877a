// "minmax scatter" (the walk, shaders/minmax/scatter.glsl) and "minmax unshadowed scatter"
// (shaders/minmax/scatter_unshadowed.glsl), each a full-screen draw or an 8x8 dispatch.
#include "passes/minmax/minmax_pass_list.hpp"

namespace vs::passes::minmax_pass {

namespace {

// The scatter image the pass writes: the caller's target, or a new one.
fg::ImageHandle scatterImage(fg::PassBuilder& b, const ScatterInputs& inputs) {
    return inputs.target.valid()
               ? inputs.target
               : b.create("scatter", {.width = inputs.width, .height = inputs.height});
}

// Declares the writes and reads common to both scatter passes; returns the version written.
fg::ImageHandle declare(fg::PassBuilder& b, const ScatterInputs& inputs, fg::ImageHandle image,
                        fg::PassForm form) {
    const fg::Access& sampled = sampledIn(form);
    b.read(inputs.surfaceDistance, sampled);
    if (inputs.tree.valid()) {
        b.read(inputs.tree, sampled);
    }
    if (inputs.bTable.valid()) {
        b.read(inputs.bTable, sampled);
        b.read(inputs.prefix, sampled);
    }
    // Both forms write every pixel.
    return form == fg::PassForm::Compute ? b.write(image, fg::access::kStorageWriteCompute)
                                         : b.writeColor(image, 0);
}

fg::ImageHandle addScatterPass(fg::FrameGraph& graph, const Env& env, const char* name,
                               const std::string& shader, const ScatterInputs& inputs,
                               fg::PassForm form) {
    fg::ImageHandle scatter;
    graph.addPass(name, form, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        const fg::ImageHandle image = scatterImage(b, inputs);
        scatter = declare(b, inputs, image, form);
        return [env, shader, form, inputs, image](fg::PassContext& ctx) {
            const vk::Pipeline& pipeline = pipelineFor(env, shader, form);
            vk::ShaderWrites writes(pipeline);
            writeUniforms(writes, env);
            const VkSampler nearest = env.resources.nearest;
            writes.sampled("surfaceDistanceMap", ctx.image(inputs.surfaceDistance).view, nearest);
            if (inputs.tree.valid()) {
                writes.sampled("tree", ctx.image(inputs.tree).view, nearest);
            }
            if (inputs.bTable.valid()) {
                writes.sampled("bTable", ctx.image(inputs.bTable).view, nearest);
                writes.sampled("pTable", ctx.image(inputs.prefix).view, nearest);
            }
            writes.storageImage("scatterImage", ctx.image(image).view);  // compute form
            writes.cover(ctx.commandBuffer(), inputs.width, inputs.height);
        };
    });
    return scatter;
}

bool oneLaneGroup(const MinmaxCpuFrame& state) {
    const GpuTables* g = state.gpuTables();
    return g != nullptr && g->groups == 1 && g->sumChannels == 1;
}

}  // namespace

fg::ImageHandle addScatter(fg::FrameGraph& graph, const Env& env, const ScatterInputs& inputs,
                           fg::PassForm form) {
    const MinmaxCpuFrame& state = env.minmax.frame();
    const char* variant = state.setup.directional ? "scatter_directional"
                          : oneLaneGroup(state)   ? "scatter_epipolar_one_group"
                                                  : "scatter_epipolar";
    return addScatterPass(graph, env, "minmax scatter", shaderFor(variant, form), inputs, form);
}

fg::ImageHandle addUnshadowedScatter(fg::FrameGraph& graph, const Env& env,
                                     const ScatterInputs& inputs, fg::PassForm form) {
    const MinmaxCpuFrame& state = env.minmax.frame();
    const char* variant = state.setup.directional ? "scatter_unshadowed_directional"
                          : oneLaneGroup(state)   ? "scatter_unshadowed_one_group"
                                                  : "scatter_unshadowed";
    ScatterInputs unshadowed = inputs;
    unshadowed.tree = {};
    return addScatterPass(graph, env, "minmax unshadowed scatter", shaderFor(variant, form),
                          unshadowed, form);
}

}  // namespace vs::passes::minmax_pass
