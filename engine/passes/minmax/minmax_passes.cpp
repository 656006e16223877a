#include "passes/minmax/minmax_passes.hpp"

#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "core/error.hpp"
#include "dx9/profile.hpp"
#include "reference/camera_rays.hpp"
#include "vk/context.hpp"
#include "vk/pipeline.hpp"

namespace vs::passes {

namespace {

constexpr VkShaderStageFlags kFragment = VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr uint32_t kMinmaxBinding = 5;

const char* rectifyShader(const scene::Scene& scene, bool shadowed) {
    switch (scene.light.type) {
        case scene::LightType::Point:
            return shadowed ? "minmax/rectify_point.frag" : "minmax/rectify_unshadowed.frag";
        case scene::LightType::Directional:
            return shadowed ? "minmax/rectify_directional.frag" : "minmax/rectify_unshadowed.frag";
        case scene::LightType::Spot:
            if (!shadowed) {
                if (scene.light.texture) {
                    fail(
                        "{}: the min-max method: a projector texture on a scene without "
                        "geometry is not supported yet",
                        scene.source);
                }
                return "minmax/rectify_spot_unshadowed.frag";
            }
            return scene.light.texture ? "minmax/rectify_spot_textured.frag"
                                       : "minmax/rectify_spot.frag";
    }
    return "";
}

// The frame's table images in the graph: as the slot's last frame left them, or, when the
// slot's images do not hold this frame's tables yet, written first by a copy from staging.
struct TableImports {
    fg::ImageHandle b;       ///< B
    fg::ImageHandle second;  ///< P, or the per-column Gamma of a spot light
};

TableImports importTables(fg::FrameGraph& graph, const MinmaxState& minmax) {
    if (minmax.frame().tables() == nullptr) {
        return {};
    }
    const fg::Access& sampled = fg::access::kSampledFragment;
    const vk::Image& b = *minmax.bTable();
    const vk::Image& second = minmax.frame().textured ? *minmax.gammaColumn() : *minmax.pTable();
    const char* secondName = minmax.frame().textured ? "svd-Gamma-per-column" : "svd-P";
    if (!minmax.uploadPending()) {
        return {graph.importImage("svd-B", b.physical(), sampled, sampled),
                graph.importImage(secondName, second.physical(), sampled, sampled)};
    }
    // Written whole by the copy, so what the images held before is discarded.
    TableImports out{graph.importImage("svd-B", b.physical(), fg::access::kNone, sampled),
                     graph.importImage(secondName, second.physical(), fg::access::kNone, sampled)};
    graph.addPass("upload svd tables", fg::PassForm::Transfer,
                  [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
                      out.b = builder.write(out.b, fg::access::kTransferDst);
                      out.second = builder.write(out.second, fg::access::kTransferDst);
                      return [&minmax](fg::PassContext& ctx) {
                          minmax.recordUpload(ctx.commandBuffer());
                      };
                  });
    return out;
}

void setScissor(VkCommandBuffer cmd, glm::uvec2 origin, uint32_t width, uint32_t height) {
    const VkRect2D scissor{{int32_t(origin.x), int32_t(origin.y)}, {width, height}};
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

// Binding 0, the frame's constants, and the min-max method's (every min-max pass has both).
void writeUniforms(vk::DescriptorWrites& writes, const PassResources& resources,
                   VkBuffer minmaxBuffer) {
    writes.uniformBuffer(0, resources.frameUniforms, 0, resources.frameUniformBytes);
    writes.uniformBuffer(kMinmaxBinding, minmaxBuffer, 0, sizeof(MinmaxUniforms));
}

// The one scattering pass of an unshadowed frame (minmax/scatter_unshadowed.glsl): each ray's
// whole length as one lit run from the tables (a directional light: in closed form), the
// pixels near the epipole marched in the same pass.
fg::ImageHandle addUnshadowedScatterPass(fg::FrameGraph& graph, const PassResources& resources,
                                         const MinmaxState& minmax, const MinmaxInputs& inputs,
                                         fg::ImageHandle bTable, fg::ImageHandle prefix,
                                         fg::ImageHandle target) {
    fg::ImageHandle scatter;
    graph.addPass(
        "minmax unshadowed scatter", fg::PassForm::Fragment,
        [&](fg::PassBuilder& b) -> fg::ExecuteFn {
            const fg::ImageHandle image =
                target.valid()
                    ? target
                    : b.create("scatter", {.width = inputs.width, .height = inputs.height});
            b.read(inputs.surfaceDistance, fg::access::kSampledFragment);
            if (bTable.valid()) {
                b.read(bTable, fg::access::kSampledFragment);
                b.read(prefix, fg::access::kSampledFragment);
            }
            scatter = b.writeColor(image, 0);  // the full-screen draw writes every pixel
            const bool directional = minmax.frame().setup.directional;
            const GpuTables* g = minmax.frame().gpuTables();
            const char* shader = directional ? "minmax/scatter_unshadowed_directional.frag"
                                 : g != nullptr && g->groups == 1 && g->sumChannels == 1
                                     ? "minmax/scatter_unshadowed_one_group.frag"
                                     : "minmax/scatter_unshadowed.frag";
            const VkBuffer minmaxBuffer = minmax.uniformBuffer();
            const fg::ImageHandle distance = inputs.surfaceDistance;
            return [&resources, directional, shader, minmaxBuffer, distance, bTable,
                    prefix](fg::PassContext& ctx) {
                std::vector<vk::Binding> bindings{
                    {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFragment},
                    {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment},
                    {kMinmaxBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFragment}};
                if (!directional) {
                    for (uint32_t binding : {8u, 9u}) {
                        bindings.push_back(
                            {binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment});
                    }
                }
                const vk::Pipeline& pipeline =
                    resources.pipelines.graphics({.fragmentShader = shader,
                                                  .colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT},
                                                  .bindings = bindings});
                vk::DescriptorWrites writes;
                writeUniforms(writes, resources, minmaxBuffer);
                writes.sampled(3, ctx.image(distance).view, resources.nearest);
                if (!directional) {
                    writes.sampled(8, ctx.image(bTable).view, resources.nearest);
                    writes.sampled(9, ctx.image(prefix).view, resources.nearest);
                }
                pipeline.bind(ctx.commandBuffer());
                pipeline.push(ctx.commandBuffer(), writes);
                vkCmdDraw(ctx.commandBuffer(), 3, 1, 0, 0);
            };
        });
    return scatter;
}

}  // namespace

fg::ImageHandle addMinmaxPasses(fg::FrameGraph& graph, const PassResources& resources,
                                const MinmaxState& minmax, const MinmaxInputs& inputs,
                                fg::ImageHandle target) {
    const scene::Scene& scene = resources.scene;
    const MinmaxCpuFrame& state = minmax.frame();
    const uint32_t slices = state.setup.slices;
    const uint32_t columns = state.setup.columns;
    const VkBuffer minmaxBuffer = minmax.uniformBuffer();
    const auto pushUniforms = [&resources, minmaxBuffer](vk::DescriptorWrites& writes) {
        writeUniforms(writes, resources, minmaxBuffer);
    };
    const fg::Access& sampled = fg::access::kSampledFragment;
    const TableImports tables = importTables(graph, minmax);

    // Rectification: S as level 0 of the tree atlas (and T for spot lights, same layout).
    const TreeAtlas& atlas = state.atlas;
    const fg::ImageDesc atlasDesc{
        .width = atlas.atlasWidth, .height = atlas.atlasHeight, .format = VK_FORMAT_R32G32_SFLOAT};
    // tree[0] ends up holding S and every level; tree[1] holds the odd levels on their way.
    fg::ImageHandle tree[2];
    fg::ImageHandle t;
    // Unshadowed, a ray is lit over its whole length: no tree to build or walk, and the
    // rectification is needed only for a spot light's T (its falloff).
    if (inputs.unshadowed && resources.shadowed) {
        fail("{}: the min-max passes: unshadowed, yet a shadow map is bound", scene.source);
    }
    const bool walked = !inputs.unshadowed;
    if (walked || state.textured) {
        graph.addPass("rectify", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
            tree[0] = b.writeColor(b.create("minmax-tree", atlasDesc), 0);
            if (state.textured) {
                t = b.writeColor(b.create("rectified-T",
                                          {.width = atlas.atlasWidth, .height = atlas.atlasHeight}),
                                 1);
            }
            if (inputs.shadowMap.valid()) {
                b.read(inputs.shadowMap, sampled);
            }
            const std::string shader = rectifyShader(scene, resources.shadowed);
            const bool textured = state.textured;
            const fg::ImageHandle shadowMap = inputs.shadowMap;
            return [&resources, pushUniforms, shader, textured, shadowMap, columns,
                    slices](fg::PassContext& ctx) {
                std::vector<VkFormat> formats{VK_FORMAT_R32G32_SFLOAT};
                if (textured) {
                    formats.push_back(VK_FORMAT_R32G32B32A32_SFLOAT);
                }
                const vk::Pipeline& pipeline = resources.pipelines.graphics(
                    {.fragmentShader = shader,
                     .colorFormats = formats,
                     .bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFragment},
                                  {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment},
                                  {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment},
                                  {kMinmaxBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFragment}}});
                vk::DescriptorWrites writes;
                pushUniforms(writes);
                if (shadowMap.valid()) {
                    writes.sampled(1, ctx.image(shadowMap).view, resources.nearest);
                }
                if (resources.scene.light.texture) {
                    writes.sampled(2, resources.lightTexture, resources.linear);
                }
                VkCommandBuffer cmd = ctx.commandBuffer();
                pipeline.bind(cmd);
                pipeline.push(cmd, writes);
                setScissor(cmd, {0, 0}, columns, slices);  // level 0's rectangle
                vkCmdDraw(cmd, 3, 1, 0, 0);
            };
        });
    }

    // The min-max tree: level k into tree[k % 2], reading level k - 1 from the other one.
    const size_t levels = walked ? atlas.width.size() : 1;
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
                const glm::vec4 sourceInfo(glm::vec2(atlas.origin[k - 1]),
                                           float(atlas.width[k - 1]), 0.0f);
                const glm::vec4 targetInfo(glm::vec2(atlas.origin[k]), float(atlas.atlasWidth),
                                           float(atlas.atlasHeight));
                const glm::uvec2 origin = atlas.origin[k];
                const uint32_t width = atlas.width[k];
                return [&resources, source, sourceInfo, targetInfo, origin, width,
                        slices](fg::PassContext& ctx) {
                    const vk::Pipeline& pipeline = resources.pipelines.graphics(
                        {.fragmentShader = "minmax/minmax_level.frag",
                         .colorFormats = {VK_FORMAT_R32G32_SFLOAT},
                         .bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment}},
                         .pushConstantBytes = 2 * sizeof(glm::vec4)});
                    vk::DescriptorWrites writes;
                    writes.sampled(0, ctx.image(source).view, resources.nearest);
                    VkCommandBuffer cmd = ctx.commandBuffer();
                    pipeline.bind(cmd);
                    pipeline.push(cmd, writes);
                    const glm::vec4 params[2] = {sourceInfo, targetInfo};
                    pipeline.pushConstants(cmd, params, sizeof(params));
                    setScissor(cmd, origin, width, slices);  // only this level's rectangle
                    vkCmdDraw(cmd, 3, 1, 0, 0);
                };
            });
    }
    if (levels > 1) {
        graph.addPass(
            "minmax merge", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
                const fg::ImageHandle odd = tree[1];
                b.read(odd, sampled);
                tree[0] = b.writeColor(tree[0], 0, fg::LoadOp::Load);
                const glm::vec4 size(float(atlas.atlasWidth), float(atlas.atlasHeight), 0.0f, 0.0f);
                return [&resources, atlas, odd, size, slices](fg::PassContext& ctx) {
                    const vk::Pipeline& pipeline = resources.pipelines.graphics(
                        {.fragmentShader = "minmax/minmax_merge.frag",
                         .colorFormats = {VK_FORMAT_R32G32_SFLOAT},
                         .bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment}},
                         .pushConstantBytes = sizeof(glm::vec4)});
                    vk::DescriptorWrites writes;
                    writes.sampled(0, ctx.image(odd).view, resources.nearest);
                    VkCommandBuffer cmd = ctx.commandBuffer();
                    pipeline.bind(cmd);
                    pipeline.push(cmd, writes);
                    pipeline.pushConstants(cmd, size);
                    for (size_t k = 1; k < atlas.width.size(); k += 2) {  // each odd level
                        setScissor(cmd, atlas.origin[k], atlas.width[k], slices);
                        vkCmdDraw(cmd, 3, 1, 0, 0);
                    }
                };
            });
    }

    // Prefix sums of Gamma_i T per row (spot lights), by log-step passes.
    fg::ImageHandle prefix;
    fg::ImageHandle bTable;
    if (state.tables() != nullptr) {
        bTable = tables.b;
        prefix = state.textured ? fg::ImageHandle{} : tables.second;
    }
    if (state.textured) {
        const GpuTables& g = *state.gpuTables();
        // Texel x holds P at column edge min(x * stride, columns).
        const uint32_t coarse = (columns + state.prefixStride - 1) / state.prefixStride;
        const fg::ImageDesc desc{.width = coarse + 1, .height = slices * g.sumChannels * g.groups};
        const fg::ImageHandle gammaColumn = tables.second;
        graph.addPass(
            "prefix init", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
                b.read(t, sampled);
                b.read(gammaColumn, sampled);
                prefix = b.writeColor(b.create("prefix-0", desc), 0);
                const fg::ImageHandle tHandle = t;
                return [&resources, pushUniforms, tHandle, gammaColumn](fg::PassContext& ctx) {
                    const vk::Pipeline& pipeline = resources.pipelines.graphics(
                        {.fragmentShader = "minmax/prefix_init.frag",
                         .colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT},
                         .bindings = {
                             {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFragment},
                             {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment},
                             {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment},
                             {kMinmaxBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFragment}}});
                    vk::DescriptorWrites writes;
                    pushUniforms(writes);
                    writes.sampled(1, ctx.image(tHandle).view, resources.nearest);
                    writes.sampled(2, ctx.image(gammaColumn).view, resources.nearest);
                    pipeline.bind(ctx.commandBuffer());
                    pipeline.push(ctx.commandBuffer(), writes);
                    vkCmdDraw(ctx.commandBuffer(), 3, 1, 0, 0);
                };
            });
        // Texel 0 is 0, so `coarse` texels to the left of texel `coarse` is everything.
        uint32_t step = 0;
        for (uint32_t reach = 1; reach < coarse; reach *= kPrefixRadix, ++step) {
            graph.addPass(fmt::format("prefix step {}", step), fg::PassForm::Fragment,
                          [&](fg::PassBuilder& b) -> fg::ExecuteFn {
                              const fg::ImageHandle source = prefix;
                              b.read(source, sampled);
                              prefix = b.writeColor(
                                  b.create(fmt::format("prefix-{}", step + 1), desc), 0);
                              const glm::vec4 size(float(desc.width), float(desc.height),
                                                   float(reach), float(kPrefixRadix));
                              return [&resources, source, size](fg::PassContext& ctx) {
                                  const vk::Pipeline& pipeline = resources.pipelines.graphics(
                                      {.fragmentShader = "minmax/prefix_step.frag",
                                       .colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT},
                                       .bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                                     kFragment}},
                                       .pushConstantBytes = sizeof(glm::vec4)});
                                  vk::DescriptorWrites writes;
                                  writes.sampled(0, ctx.image(source).view, resources.nearest);
                                  pipeline.bind(ctx.commandBuffer());
                                  pipeline.push(ctx.commandBuffer(), writes);
                                  pipeline.pushConstants(ctx.commandBuffer(), size);
                                  vkCmdDraw(ctx.commandBuffer(), 3, 1, 0, 0);
                              };
                          });
        }
    }

    if (!walked) {
        return addUnshadowedScatterPass(graph, resources, minmax, inputs, bTable, prefix, target);
    }

    // The traversal.
    fg::ImageHandle scatter;
    graph.addPass(
        "minmax scatter", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
            const fg::ImageHandle image =
                target.valid()
                    ? target
                    : b.create("scatter", {.width = inputs.width, .height = inputs.height});
            b.read(inputs.surfaceDistance, sampled);
            b.read(tree[0], sampled);
            if (bTable.valid()) {
                b.read(bTable, sampled);
                b.read(prefix, sampled);
            }
            scatter = b.writeColor(image, 0);  // the full-screen draw writes every pixel
            const bool directional = state.setup.directional;
            const GpuTables* g = state.gpuTables();
            const bool oneGroup = g != nullptr && g->groups == 1 && g->sumChannels == 1;
            const fg::ImageHandle distance = inputs.surfaceDistance;
            const fg::ImageHandle treeHandle = tree[0];
            const fg::ImageHandle bHandle = bTable;
            const fg::ImageHandle pHandle = prefix;
            return [&resources, pushUniforms, directional, oneGroup, distance, treeHandle, bHandle,
                    pHandle](fg::PassContext& ctx) {
                std::vector<vk::Binding> bindings{
                    {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFragment},
                    {kMinmaxBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFragment}};
                for (uint32_t binding : {3u, 4u, 8u, 9u}) {
                    bindings.push_back(
                        {binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment});
                }
                const vk::Pipeline& pipeline = resources.pipelines.graphics(
                    {.fragmentShader = directional ? "minmax/scatter_directional.frag"
                                       : oneGroup  ? "minmax/scatter_epipolar_one_group.frag"
                                                   : "minmax/scatter_epipolar.frag",
                     .colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT},
                     .bindings = bindings});
                vk::DescriptorWrites writes;
                pushUniforms(writes);
                writes.sampled(3, ctx.image(distance).view, resources.nearest);
                writes.sampled(4, ctx.image(treeHandle).view, resources.nearest);
                if (bHandle.valid()) {
                    writes.sampled(8, ctx.image(bHandle).view, resources.nearest);
                    writes.sampled(9, ctx.image(pHandle).view, resources.nearest);
                }
                pipeline.bind(ctx.commandBuffer());
                pipeline.push(ctx.commandBuffer(), writes);
                vkCmdDraw(ctx.commandBuffer(), 3, 1, 0, 0);
            };
        });

    if (!state.epipolePass && !inputs.alwaysEpipolePass) {
        return scatter;
    }
    graph.addPass(
        "epipole march", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
            b.read(inputs.surfaceDistance, sampled);
            if (inputs.shadowMap.valid()) {
                b.read(inputs.shadowMap, sampled);
            }
            scatter = b.writeColor(scatter, 0, fg::LoadOp::Load);
            const std::string shader =
                fmt::format("minmax/epipole_{}.frag", shaderSuffix(shadowVariantFor(resources)));
            const fg::ImageHandle distance = inputs.surfaceDistance;
            const fg::ImageHandle shadowMap = inputs.shadowMap;
            const bool textured = shadowVariantFor(resources) == ShadowVariant::Map2DTextured;
            return [&resources, pushUniforms, shader, distance, shadowMap,
                    textured](fg::PassContext& ctx) {
                const vk::Pipeline& pipeline = resources.pipelines.graphics(
                    {.fragmentShader = shader,
                     .colorFormats = {VK_FORMAT_R32G32B32A32_SFLOAT},
                     .bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFragment},
                                  {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment},
                                  {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment},
                                  {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment},
                                  {kMinmaxBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFragment}}});
                vk::DescriptorWrites writes;
                pushUniforms(writes);
                if (shadowMap.valid()) {
                    writes.sampled(1, ctx.image(shadowMap).view, resources.nearest);
                }
                if (textured) {
                    writes.sampled(2, resources.lightTexture, resources.linear);
                }
                writes.sampled(3, ctx.image(distance).view, resources.nearest);
                pipeline.bind(ctx.commandBuffer());
                pipeline.push(ctx.commandBuffer(), writes);
                vkCmdDraw(ctx.commandBuffer(), 3, 1, 0, 0);
            };
        });
    return scatter;
}

}  // namespace vs::passes
