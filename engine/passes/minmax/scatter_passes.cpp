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

// Declares the writes and reads common to the scatter passes; returns the version written.
fg::ImageHandle declare(fg::PassBuilder& b, const ScatterInputs& inputs, fg::ImageHandle image,
                        fg::PassForm form, fg::LoadOp load = fg::LoadOp::DontCare) {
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
    // Both forms write every pixel, but the edge walks, which keep the others (load).
    return form == fg::PassForm::Compute ? b.write(image, fg::access::kStorageWriteCompute)
                                         : b.writeColor(image, 0, load);
}

// The descriptors of a scatter pass and its full-screen draw or dispatch.
void drawScatter(fg::PassContext& ctx, const Env& env, const vk::Pipeline& pipeline,
                 const ScatterInputs& inputs, fg::ImageHandle image) {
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
}

fg::ImageHandle addScatterPass(fg::FrameGraph& graph, const Env& env, const char* name,
                               const std::string& shader, const ScatterInputs& inputs,
                               fg::PassForm form, const char* imageName = "scatter") {
    fg::ImageHandle scatter;
    graph.addPass(name, form, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        const fg::ImageHandle image = scatterImage(b, inputs, imageName);
        scatter = declare(b, inputs, image, form);
        return [env, shader, form, inputs, image](fg::PassContext& ctx) {
            drawScatter(ctx, env, pipelineFor(env, shader, form), inputs, image);
        };
    });
    return scatter;
}

// The fragment form's pixels with epipolar sampling, two passes over a pixel mask
// ("walk-mask"): "minmax scatter" writes the samples' value where they serve and marks the
// pixels they do not (ray_samples.glsl); "minmax edge walks" walks those (the walk's own
// shader) under the mask's depth test.
fg::ImageHandle addSampledPixelsFragment(fg::FrameGraph& graph, const Env& env,
                                         const std::string& variant, const ScatterInputs& inputs) {
    fg::ImageHandle scatter;
    fg::ImageHandle mask;
    graph.addPass(
        "minmax scatter", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
            const fg::ImageHandle image = scatterImage(b, inputs, "scatter");
            scatter = declare(b, inputs, image, fg::PassForm::Fragment);
            const fg::ImageHandle created = b.create(
                "walk-mask",
                {.width = inputs.width, .height = inputs.height, .format = kPixelMaskFormat});
            mask = b.writeDepth(created, fg::LoadOp::DontCare);  // every pixel marked
            return [env, variant, inputs, image](fg::PassContext& ctx) {
                drawScatter(
                    ctx, env,
                    maskedPipelineFor(
                        env, shaderFor("scatter_sampled_" + variant, fg::PassForm::Fragment),
                        PixelMaskUse::Mark),
                    inputs, image);
            };
        });
    fg::ImageHandle walked;
    graph.addPass(
        "minmax edge walks", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
            ScatterInputs walks = inputs;
            walks.raySamples = {};
            walked = declare(b, walks, scatter, fg::PassForm::Fragment, fg::LoadOp::Load);
            (void)b.writeDepth(mask, fg::LoadOp::Load);  // tested, not written
            return [env, variant, walks, scatter](fg::PassContext& ctx) {
                drawScatter(
                    ctx, env,
                    maskedPipelineFor(env, shaderFor("scatter_" + variant, fg::PassForm::Fragment),
                                      PixelMaskUse::Test),
                    walks, scatter);
            };
        });
    return walked;
}

/// The shader variant's suffix for the tables' lane groups (lit_runs.glsl): grey tables of
/// one or two groups (up to 4 or 8 terms) and RGB tables of one group a channel get the
/// variants whose unrolled lane loops are that short; the rest, the loops over all 12.
std::string laneGroupSuffix(const MinmaxCpuFrame& state) {
    const GpuTables* g = state.gpuTables();
    if (g == nullptr) {
        return "";
    }
    const bool grey = g->sumChannels == 1;
    if (g->groups == 1) {
        return grey ? "_one_group" : g->sumChannels == 3 ? "_rgb_one_group" : "";
    }
    return grey && g->groups == 2 ? "_two_groups" : "";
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
    if (form == fg::PassForm::Fragment) {
        return addSampledPixelsFragment(graph, env, variant, pixels);
    }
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
