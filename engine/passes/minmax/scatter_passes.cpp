// "minmax scatter" (the walk, shaders/minmax/scatter.glsl), with epipolar sampling its
// "minmax ray samples" (shaders/minmax/ray_samples.glsl), and "minmax unshadowed scatter"
// (shaders/minmax/scatter_unshadowed.glsl), each a full-screen draw or an 8x8 dispatch.
#include <string>

#include "passes/minmax/minmax_pass_list.hpp"

namespace vs::passes::minmax_pass {

namespace {

// The image a pass writes: the caller's target, or a new one of that name.
fg::ImageHandle scatterImage(fg::PassBuilder& b, const ScatterInputs& inputs, const char* name) {
    return inputs.target.valid() ? inputs.target
                                 : b.create(name, {.width = inputs.width, .height = inputs.height});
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
    if (inputs.raySamples.valid()) {
        b.read(inputs.raySamples, sampled);
    }
    // Both forms write every pixel.
    return form == fg::PassForm::Compute ? b.write(image, fg::access::kStorageWriteCompute)
                                         : b.writeColor(image, 0);
}

fg::ImageHandle addScatterPass(fg::FrameGraph& graph, const Env& env, const char* name,
                               const std::string& shader, const ScatterInputs& inputs,
                               fg::PassForm form, const char* imageName = "scatter") {
    fg::ImageHandle scatter;
    graph.addPass(name, form, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        const fg::ImageHandle image = scatterImage(b, inputs, imageName);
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
            if (inputs.raySamples.valid()) {
                writes.sampled("raySamples", ctx.image(inputs.raySamples).view, nearest);
            }
            writes.storageImage("scatterImage", ctx.image(image).view);  // compute form
            writes.cover(ctx.commandBuffer(), inputs.width, inputs.height);
        };
    });
    return scatter;
}

/// The shader variant's suffix for the tables' lane groups (lit_runs.glsl): grey tables of
/// one or two groups (up to 4 or 8 terms) get the variants whose unrolled lane loops are that
/// short; the rest, the loops over all 12.
std::string laneGroupSuffix(const MinmaxCpuFrame& state) {
    const GpuTables* g = state.gpuTables();
    if (g == nullptr || g->sumChannels != 1) {
        return "";
    }
    return g->groups == 1 ? "_one_group" : g->groups == 2 ? "_two_groups" : "";
}

}  // namespace

fg::ImageHandle addScatter(fg::FrameGraph& graph, const Env& env, const ScatterInputs& inputs,
                           fg::PassForm form) {
    const MinmaxCpuFrame& state = env.minmax.frame();
    const std::string variant =
        state.setup.directional ? std::string("directional") : "epipolar" + laneGroupSuffix(state);
    if (state.samples.columns == 0) {
        return addScatterPass(graph, env, "minmax scatter", shaderFor("scatter_" + variant, form),
                              inputs, form);
    }
    // The samples' grid: a row per tree row, sampled in beta (minmax::RaySampleGrid).
    ScatterInputs samples = inputs;
    samples.width = state.samples.columns;
    samples.height = state.setup.slices;
    samples.target = {};
    ScatterInputs pixels = inputs;
    pixels.raySamples =
        addScatterPass(graph, env, "minmax ray samples", shaderFor("ray_samples_" + variant, form),
                       samples, form, "ray-samples");
    return addScatterPass(graph, env, "minmax scatter",
                          shaderFor("scatter_sampled_" + variant, form), pixels, form);
}

fg::ImageHandle addUnshadowedScatter(fg::FrameGraph& graph, const Env& env,
                                     const ScatterInputs& inputs, fg::PassForm form) {
    const MinmaxCpuFrame& state = env.minmax.frame();
    const std::string variant = state.setup.directional
                                    ? std::string("scatter_unshadowed_directional")
                                    : "scatter_unshadowed" + laneGroupSuffix(state);
    ScatterInputs unshadowed = inputs;
    unshadowed.tree = {};
    return addScatterPass(graph, env, "minmax unshadowed scatter", shaderFor(variant, form),
                          unshadowed, form);
}

}  // namespace vs::passes::minmax_pass
