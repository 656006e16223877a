// The per-row min-max tree. Fragment form: "minmax level k" for k = 1 .. levels-1, ping-pong
// between "minmax-tree" (even levels) and "minmax-odd-levels", then "minmax merge" copies the
// odd levels over (minmax_level.frag, minmax_merge.frag). Compute form: "minmax tree", one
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

fg::ImageHandle addTree(fg::FrameGraph& graph, const Env& env, fg::ImageHandle level0,
                        fg::PassForm form) {
    const TreeAtlas& atlas = env.minmax.frame().atlas;
    const uint32_t slices = env.minmax.frame().setup.slices;
    const size_t levels = atlas.width.size();
    if (levels <= 1) {
        return level0;
    }
    if (form == fg::PassForm::Compute) {
        return addTreeCompute(graph, env, level0);
    }
    const fg::Access& sampled = fg::access::kSampledFragment;
    const fg::ImageDesc atlasDesc{
        .width = atlas.atlasWidth, .height = atlas.atlasHeight, .format = VK_FORMAT_R32G32_SFLOAT};
    // tree[0] ends up holding S and every level; tree[1] holds the odd levels on their way.
    fg::ImageHandle tree[2] = {level0, {}};
    for (size_t k = 1; k < levels; ++k) {
        const size_t parity = k % 2;
        graph.addPass(
            fmt::format("minmax level {}", k), fg::PassForm::Fragment,
            [&](fg::PassBuilder& b) -> fg::ExecuteFn {
                const fg::ImageHandle source = tree[1 - parity];
                b.read(source, sampled);
                const bool first = !tree[parity].valid();
                if (first) {
                    tree[parity] = b.create("minmax-odd-levels", atlasDesc);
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
                         .colorFormats = {VK_FORMAT_R32G32_SFLOAT},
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
        const fg::ImageHandle odd = tree[1];
        b.read(odd, sampled);
        tree[0] = b.writeColor(tree[0], 0, fg::LoadOp::Load);
        const MinmaxMergeParams size{
            .size = glm::vec4(float(atlas.atlasWidth), float(atlas.atlasHeight), 0.0f, 0.0f)};
        return [env, atlas, odd, size, slices](fg::PassContext& ctx) {
            const vk::Pipeline& pipeline =
                env.resources.pipelines.graphics({.fragmentShader = "minmax/minmax_merge.frag",
                                                  .colorFormats = {VK_FORMAT_R32G32_SFLOAT},
                                                  .pushConstantBytes = sizeof(MinmaxMergeParams)});
            vk::ShaderWrites writes(pipeline);
            writes.sampled("oddLevels", ctx.image(odd).view, env.resources.nearest);
            VkCommandBuffer cmd = ctx.commandBuffer();
            writes.bindAndPush(cmd);
            pipeline.pushConstants(cmd, size);
            for (size_t k = 1; k < atlas.width.size(); k += 2) {  // each odd level
                setScissor(cmd, atlas.origin[k], atlas.width[k], slices);
                vkCmdDraw(cmd, 3, 1, 0, 0);
            }
        };
    });
    return tree[0];
}

}  // namespace vs::passes::minmax_pass
