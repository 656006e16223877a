// "rectify": S[alpha, column] as level 1 of the tree atlas (two columns a texel), and T for
// spot lights (shaders/minmax/rectify.glsl, both forms; the fragment form's T in "rectify T").
#include "core/error.hpp"
#include "passes/minmax/minmax_pass_list.hpp"

namespace vs::passes::minmax_pass {

namespace {

const char* rectifyShader(const scene::Scene& scene, bool shadowed, bool compute) {
    switch (scene.light.type) {
        case scene::LightType::Point:
            return shadowed ? "rectify_point" : "rectify_unshadowed";
        case scene::LightType::Directional:
            return shadowed ? "rectify_directional" : "rectify_unshadowed";
        case scene::LightType::Spot:
            if (!shadowed) {
                if (scene.light.texture) {
                    fail(
                        "{}: the min-max method: a projector texture on a scene without "
                        "geometry is not supported yet",
                        scene.source);
                }
                return "rectify_spot_unshadowed";
            }
            // The fragment form's S needs no texture: "rectify T" reads it.
            return scene.light.texture && compute ? "rectify_spot_textured" : "rectify_spot";
    }
    return "";
}

/// "rectify T", the fragment form's T of a spot light in a pass of its own (rectify.glsl).
fg::ImageHandle addRectifyLightFactor(fg::FrameGraph& graph, const Env& env) {
    const MinmaxCpuFrame& state = env.minmax.frame();
    fg::ImageHandle out;
    graph.addPass("rectify T", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        const fg::ImageHandle t = b.create(
            "rectified-T", {.width = state.atlas.atlasWidth, .height = state.atlas.atlasHeight});
        out = b.writeColor(t, 0);
        const std::string shader =
            shaderFor(env.resources.scene.light.texture ? "rectify_light_factor_textured"
                                                        : "rectify_light_factor",
                      fg::PassForm::Fragment);
        const VkRect2D scissor{{0, 0}, {state.setup.columns, state.setup.slices}};
        return [env, shader, scissor](fg::PassContext& ctx) {
            vk::ShaderWrites writes(pipelineFor(env, shader, fg::PassForm::Fragment));
            writeUniforms(writes, env);
            if (env.resources.scene.light.texture) {
                writes.sampled("lightTexture", env.resources.lightTexture, env.resources.linear);
            }
            VkCommandBuffer cmd = ctx.commandBuffer();
            writes.bindAndPush(cmd);
            vkCmdSetScissor(cmd, 0, 1, &scissor);  // a texel a column and a slice
            vkCmdDraw(cmd, 3, 1, 0, 0);
        };
    });
    return out;
}

}  // namespace

RectifyOutputs addRectify(fg::FrameGraph& graph, const Env& env, fg::ImageHandle shadowMap,
                          fg::PassForm form) {
    const MinmaxCpuFrame& state = env.minmax.frame();
    const TreeAtlas& atlas = state.atlas;
    const bool compute = form == fg::PassForm::Compute;
    RectifyOutputs out;
    graph.addPass("rectify", form, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        const fg::ImageHandle tree = b.create(
            "minmax-tree",
            {.width = atlas.atlasWidth, .height = atlas.atlasHeight, .format = kTreeFormat});
        fg::ImageHandle t;
        // The fragment form rectifies T in a pass of its own ("rectify T").
        if (state.textured && compute) {
            t = b.create("rectified-T", {.width = atlas.atlasWidth, .height = atlas.atlasHeight});
        }
        if (compute) {
            out.tree = b.write(tree, fg::access::kStorageWriteCompute);
            if (t.valid()) {
                out.t = b.write(t, fg::access::kStorageWriteCompute);
            }
        } else {
            out.tree = b.writeColor(tree, 0);
        }
        if (shadowMap.valid()) {
            b.read(shadowMap, sampledIn(form));
        }
        const std::string shader =
            shaderFor(rectifyShader(env.resources.scene, env.resources.shadowed, compute), form);
        const uint32_t levelOne = atlas.width[1];
        const uint32_t slices = state.setup.slices;
        return [env, shader, form, compute, shadowMap, tree, t, levelOne,
                slices](fg::PassContext& ctx) {
            std::vector<VkFormat> formats{kTreeFormat};
            if (t.valid()) {
                formats.push_back(VK_FORMAT_R32G32B32A32_SFLOAT);
            }
            const vk::Pipeline& pipeline = pipelineFor(env, shader, form, formats);
            vk::ShaderWrites writes(pipeline);
            writeUniforms(writes, env);
            if (shadowMap.valid()) {
                writes.sampled("shadowMap", ctx.image(shadowMap).view, env.resources.nearest);
            }
            if (env.resources.scene.light.texture) {
                writes.sampled("lightTexture", env.resources.lightTexture, env.resources.linear);
            }
            VkCommandBuffer cmd = ctx.commandBuffer();
            if (compute) {
                writes.storageImage("levelOneImage", ctx.image(tree).view);
                if (t.valid()) {
                    writes.storageImage("lightFactorImage", ctx.image(t).view);
                }
                writes.bindAndPush(cmd);
                pipeline.dispatchCovering(cmd, levelOne, slices);  // level 1's rectangle
                return;
            }
            writes.bindAndPush(cmd);
            const VkRect2D scissor{{0, 0}, {levelOne, slices}};  // level 1's rectangle
            vkCmdSetScissor(cmd, 0, 1, &scissor);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        };
    });
    if (state.textured && !compute) {
        out.t = addRectifyLightFactor(graph, env);
    }
    return out;
}

}  // namespace vs::passes::minmax_pass
