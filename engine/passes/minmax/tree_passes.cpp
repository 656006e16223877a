// The per-row min-max tree above level 1 (which rectify writes), texels holding a node's two
// children (tree_atlas.hpp). Fragment form: "minmax level k" for k = 2 .. levels-1, ping-pong
// between "minmax-tree" (odd levels) and "minmax-even-levels", then "minmax merge" copies the
// even levels over (minmax_level.frag, minmax_merge.frag). Compute form: "minmax tree", one
// dispatch, a workgroup a row, every level through workgroup memory (minmax_tree.comp).
#include <fmt/format.h>

#include "passes/minmax/minmax_pass_list.hpp"
#include "passes/minmax/minmax_push_constants.hpp"

namespace vs::passes::minmax_pass {

namespace {

void setScissor(VkCommandBuffer cmd, glm::uvec2 origin, uint32_t width, uint32_t height) {
    const VkRect2D scissor{{int32_t(origin.x), int32_t(origin.y)}, {width, height}};
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

fg::ImageHandle addTreeCompute(fg::FrameGraph& graph, const Env& env, fg::ImageHandle tree) {
    fg::ImageHandle out;
    graph.addPass("minmax tree", fg::PassForm::Compute, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        out = b.write(tree, kStorageReadWriteCompute);
        const uint32_t slices = env.minmax.frame().setup.slices;
        return [env, tree, slices](fg::PassContext& ctx) {
            const vk::Pipeline& pipeline =
                env.resources.pipelines.compute({.shader = "minmax/minmax_tree.comp"});
            vk::ShaderWrites writes(pipeline);
            writeUniforms(writes, env);
            writes.storageImage("treeImage", ctx.image(tree).view);
            writes.bindAndPush(ctx.commandBuffer());
            vkCmdDispatch(ctx.commandBuffer(), slices, 1, 1);  // a workgroup a row
        };
    });
    return out;
}

}  // namespace

fg::ImageHandle addTree(fg::FrameGraph& graph, const Env& env, fg::ImageHandle levelOne,
                        fg::PassForm form) {
    const TreeAtlas& atlas = env.minmax.frame().atlas;
    const uint32_t slices = env.minmax.frame().setup.slices;
    const size_t levels = atlas.width.size();  // texel levels 1 .. levels - 1
    if (levels <= 2) {
        return levelOne;
    }
    if (form == fg::PassForm::Compute) {
        return addTreeCompute(graph, env, levelOne);
    }
    const fg::Access& sampled = fg::access::kSampledFragment;
    const fg::ImageDesc atlasDesc{
        .width = atlas.atlasWidth, .height = atlas.atlasHeight, .format = kTreeFormat};
    // tree[1] ends up holding every level; tree[0] holds the even levels on their way.
    fg::ImageHandle tree[2] = {{}, levelOne};
    for (size_t k = 2; k < levels; ++k) {
        const size_t parity = k % 2;
        graph.addPass(
            fmt::format("minmax level {}", k), fg::PassForm::Fragment,
            [&](fg::PassBuilder& b) -> fg::ExecuteFn {
                const fg::ImageHandle source = tree[1 - parity];
                b.read(source, sampled);
                const bool first = !tree[parity].valid();
                if (first) {
                    tree[parity] = b.create("minmax-even-levels", atlasDesc);
                }
                tree[parity] =
                    // First use: nothing to keep (no texel outside a level's rectangle is read).
                    b.writeColor(tree[parity], 0, first ? fg::LoadOp::DontCare : fg::LoadOp::Load);
                const MinmaxLevelParams params{
                    .source =
                        glm::vec4(glm::vec2(atlas.origin[k - 1]), float(atlas.width[k - 1]), 0.0f),
                    .target = glm::vec4(glm::vec2(atlas.origin[k]), float(atlas.atlasWidth),
                                        float(atlas.atlasHeight))};
                const glm::uvec2 origin = atlas.origin[k];
                const uint32_t width = atlas.width[k];
                return [env, source, params, origin, width, slices](fg::PassContext& ctx) {
                    const vk::Pipeline& pipeline = env.resources.pipelines.graphics(
                        {.fragmentShader = "minmax/minmax_level.frag",
                         .colorFormats = {kTreeFormat},
                         .pushConstantBytes = sizeof(MinmaxLevelParams)});
                    vk::ShaderWrites writes(pipeline);
                    writes.sampled("previous", ctx.image(source).view, env.resources.nearest);
                    VkCommandBuffer cmd = ctx.commandBuffer();
                    writes.bindAndPush(cmd);
                    pipeline.pushConstants(cmd, params);
                    setScissor(cmd, origin, width, slices);  // only this level's rectangle
                    vkCmdDraw(cmd, 3, 1, 0, 0);
                };
            });
    }
    graph.addPass("minmax merge", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        const fg::ImageHandle even = tree[0];
        b.read(even, sampled);
        tree[1] = b.writeColor(tree[1], 0, fg::LoadOp::Load);
        const MinmaxMergeParams size{
            .size = glm::vec4(float(atlas.atlasWidth), float(atlas.atlasHeight), 0.0f, 0.0f)};
        return [env, atlas, even, size, slices](fg::PassContext& ctx) {
            const vk::Pipeline& pipeline =
                env.resources.pipelines.graphics({.fragmentShader = "minmax/minmax_merge.frag",
                                                  .colorFormats = {kTreeFormat},
                                                  .pushConstantBytes = sizeof(MinmaxMergeParams)});
            vk::ShaderWrites writes(pipeline);
            writes.sampled("evenLevels", ctx.image(even).view, env.resources.nearest);
            VkCommandBuffer cmd = ctx.commandBuffer();
            writes.bindAndPush(cmd);
            pipeline.pushConstants(cmd, size);
            for (size_t k = 2; k < atlas.width.size(); k += 2) {  // each even level
                setScissor(cmd, atlas.origin[k], atlas.width[k], slices);
                vkCmdDraw(cmd, 3, 1, 0, 0);
            }
        };
    });
    return tree[1];
}

}  // namespace vs::passes::minmax_pass
