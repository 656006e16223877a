#include "passes/host_io/host_io_passes.hpp"

#include <array>

#include <fmt/format.h>

#include "passes/shadow_map/shadow_map_pass.hpp"
#include "vk/pipeline.hpp"

namespace vs::passes {

namespace {

constexpr std::array<const char*, 6> kFaceNames{"+x", "-x", "+y", "-y", "+z", "-z"};

}  // namespace

fg::ImageHandle addHostDepthPass(fg::FrameGraph& graph, const PassResources& resources,
                                 uint32_t width, uint32_t height, fg::ImageHandle hostDepth,
                                 const fg::Access& hostUse, const HostDepthParams& params) {
    fg::ImageHandle distance;
    graph.addPass("host depth", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        b.read(hostDepth, hostUse);
        distance = b.writeColor(
            b.create("surface-distance",
                     {.width = width, .height = height, .format = VK_FORMAT_R32_SFLOAT}),
            0);
        return [&resources, hostDepth, params, layout = hostUse.layout](fg::PassContext& ctx) {
            const vk::Pipeline& pipeline =
                resources.pipelines.graphics({.fragmentShader = "host/host_depth.frag",
                                              .colorFormats = {VK_FORMAT_R32_SFLOAT},
                                              .pushConstantBytes = sizeof(HostDepthParams)});
            vk::ShaderWrites writes(pipeline);
            writes.uniformBuffer("frame", resources.frameUniforms, 0, resources.frameUniformBytes);
            writes.sampled("hostDepth", ctx.image(hostDepth).view, resources.nearest, layout);
            VkCommandBuffer cmd = ctx.commandBuffer();
            writes.bindAndPush(cmd);
            pipeline.pushConstants(cmd, params);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        };
    });
    return distance;
}

fg::ImageHandle addHostShadowPasses(fg::FrameGraph& graph, const PassResources& resources,
                                    const scene::LightProjection& projection, uint32_t size,
                                    fg::ImageHandle hostShadow, const fg::Access& hostUse,
                                    const std::array<uint32_t, 6>& layersOfFace, VkBuffer uniforms,
                                    fg::ImageHandle target) {
    fg::ImageHandle map = target;
    for (uint32_t face = 0; face < projection.faces; ++face) {
        const std::string name =
            projection.faces == 6 ? fmt::format("host shadow {}", kFaceNames[face]) : "host shadow";
        graph.addPass(name, fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
            b.read(hostShadow, hostUse);
            if (!map.valid()) {
                map = b.create("shadow-map", shadowMapDesc(projection, size));
            }
            // Cleared to "no occluder": a texel no host layer sees keeps it.
            map = b.writeColor(map, 0, fg::LoadOp::Clear,
                               VkClearColorValue{{scene::kNoOccluder, 0.0f, 0.0f, 0.0f}}, 0, face);
            HostFaceParams axes{};
            if (projection.faces == 6) {
                const scene::CubeFaceAxes& f = scene::kCubeFaces[face];
                axes = {glm::vec4(glm::vec3(f.s), 0.0f), glm::vec4(glm::vec3(f.t), 0.0f),
                        glm::vec4(glm::vec3(f.m), 0.0f), glm::vec4(0.0f)};
            }
            const uint32_t layers = layersOfFace[face];
            return [&resources, hostShadow, axes, layers, uniforms,
                    layout = hostUse.layout](fg::PassContext& ctx) {
                const vk::Pipeline& pipeline =
                    resources.pipelines.graphics({.fragmentShader = "host/host_shadow.frag",
                                                  .colorFormats = {VK_FORMAT_R32_SFLOAT},
                                                  .pushConstantBytes = sizeof(HostFaceParams)});
                VkCommandBuffer cmd = ctx.commandBuffer();
                // One draw per host layer that can supply the face, each through a 2D view of
                // it; the texels no drawn layer holds keep the clear (no occluder).
                for (uint32_t layer = 0; layer < 6; ++layer) {
                    if ((layers & (1u << layer)) == 0) {
                        continue;
                    }
                    vk::ShaderWrites writes(pipeline);
                    writes.uniformBuffer("frame", resources.frameUniforms, 0,
                                         resources.frameUniformBytes);
                    writes.sampled("hostShadow", ctx.image(hostShadow).subresourceView(0, layer),
                                   resources.nearest, layout);
                    writes.uniformBuffer("hs", uniforms, 0, sizeof(HostShadowParams));
                    writes.bindAndPush(cmd);
                    HostFaceParams params = axes;
                    params.layer.x = float(layer);
                    pipeline.pushConstants(cmd, params);
                    vkCmdDraw(cmd, 3, 1, 0, 0);
                }
            };
        });
    }
    return map;
}

namespace {

vk::GraphicsPipelineDesc outputPipeline(const char* shader, std::vector<VkFormat> formats,
                                        vk::Blend blend) {
    return {.fragmentShader = shader,
            .colorFormats = std::move(formats),
            .blend = blend,
            .pushConstantBytes = sizeof(HostOutputParams)};
}

/// What the output and composite passes read (host/host_output_inputs.glsl); `scatter`
/// invalid for the NO_SCATTER variants.
void writeOutputInputs(vk::ShaderWrites& writes, const PassResources& resources,
                       fg::PassContext& ctx, fg::ImageHandle surfaceDistance,
                       fg::ImageHandle scatter) {
    writes.uniformBuffer("frame", resources.frameUniforms, 0, resources.frameUniformBytes);
    writes.sampled("surfaceDistanceMap", ctx.image(surfaceDistance).view, resources.nearest);
    if (scatter.valid()) {
        writes.sampled("scatterRadiance", ctx.image(scatter).view, resources.nearest);
    }
}

}  // namespace

void addHostOutputPass(fg::FrameGraph& graph, const PassResources& resources,
                       fg::ImageHandle scatter, fg::ImageHandle surfaceDistance,
                       fg::ImageHandle scatterTarget, fg::ImageHandle transmittanceTarget,
                       VkFormat format, bool flipRows, ScatterAlpha alpha) {
    graph.addPass("host output", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
        const bool absorbing = !scatter.valid() && resources.scene.medium.has_value();
        if (!scatter.valid() && !absorbing) {
            // No medium: nothing scatters and nothing is attenuated; the clears are the output.
            (void)b.writeColor(scatterTarget, 0, fg::LoadOp::Clear, {{0.0f, 0.0f, 0.0f, 1.0f}});
            (void)b.writeColor(transmittanceTarget, 1, fg::LoadOp::Clear,
                               {{1.0f, 1.0f, 1.0f, 1.0f}});
            return {};
        }
        // A medium that only absorbs (sigma_s = 0): no scattering pass ran; transmittance only.
        if (!absorbing) {
            b.read(scatter, fg::access::kSampledFragment);
        }
        b.read(surfaceDistance, fg::access::kSampledFragment);
        (void)b.writeColor(scatterTarget, 0);
        (void)b.writeColor(transmittanceTarget, 1);
        const HostOutputParams params{
            .mode = glm::vec4(flipRows ? 1.0f : 0.0f, 0.0f, float(static_cast<int>(alpha)), 0.0f)};
        return [&resources, scatter, surfaceDistance, format, params,
                absorbing](fg::PassContext& ctx) {
            const vk::Pipeline& pipeline = resources.pipelines.graphics(outputPipeline(
                absorbing ? "host/host_output_no_scatter.frag" : "host/host_output.frag",
                {format, format}, vk::Blend::None));
            vk::ShaderWrites writes(pipeline);
            writeOutputInputs(writes, resources, ctx, surfaceDistance, scatter);
            VkCommandBuffer cmd = ctx.commandBuffer();
            writes.bindAndPush(cmd);
            pipeline.pushConstants(cmd, params);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        };
    });
}

void addHostCompositePass(fg::FrameGraph& graph, const PassResources& resources,
                          fg::ImageHandle scatter, fg::ImageHandle surfaceDistance,
                          fg::ImageHandle colorTarget, VkFormat format, bool flipRows) {
    graph.addPass(
        "host composite", fg::PassForm::Fragment, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
            // Without `scatter` (a medium that only absorbs): the transmittance draw alone.
            const bool absorbing = !scatter.valid();
            if (!absorbing) {
                b.read(scatter, fg::access::kSampledFragment);
            }
            b.read(surfaceDistance, fg::access::kSampledFragment);
            // The surface the host drew stays: the draws blend onto it.
            (void)b.writeColor(colorTarget, 0, fg::LoadOp::Load);
            const float flip = flipRows ? 1.0f : 0.0f;
            return [&resources, scatter, surfaceDistance, format, flip,
                    absorbing](fg::PassContext& ctx) {
                VkCommandBuffer cmd = ctx.commandBuffer();
                for (const vk::Blend blend : {vk::Blend::Multiply, vk::Blend::Add}) {
                    if (absorbing && blend == vk::Blend::Add) {
                        break;
                    }
                    const vk::Pipeline& pipeline = resources.pipelines.graphics(
                        outputPipeline(absorbing ? "host/host_composite_no_scatter.frag"
                                                 : "host/host_composite.frag",
                                       {format}, blend));
                    const HostOutputParams params{
                        .mode = glm::vec4(flip, blend == vk::Blend::Multiply ? 1.0f : 0.0f, 0.0f,
                                          0.0f)};
                    vk::ShaderWrites writes(pipeline);
                    writeOutputInputs(writes, resources, ctx, surfaceDistance, scatter);
                    writes.bindAndPush(cmd);
                    pipeline.pushConstants(cmd, params);
                    vkCmdDraw(cmd, 3, 1, 0, 0);
                }
            };
        });
}

}  // namespace vs::passes
