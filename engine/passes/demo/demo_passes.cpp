#include "passes/demo/demo_passes.hpp"

#include <fmt/format.h>

#include "vk/context.hpp"
#include "vk/pipeline.hpp"
#include "vk/std140_fields.hpp"

#include "../../../shaders/demo/demo_params.glsl.h"

namespace vs::passes {

namespace {

// The fields: shaders/demo/demo_params.glsl.h.
struct DemoParams {
    VS_STD140_FIELDS(VS_DEMO_PARAMS)
};

constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

}  // namespace

struct DemoPasses::Pipelines {
    explicit Pipelines(vk::Context& context)
        : nearest(context, false),
          patternFragment(context,
                          vk::GraphicsPipelineDesc{.fragmentShader = "demo/pattern.frag",
                                                   .colorFormats = {kFormat},
                                                   .pushConstantBytes = sizeof(DemoParams)}),
          blurFragment(context, vk::GraphicsPipelineDesc{.fragmentShader = "demo/blur.frag",
                                                         .colorFormats = {kFormat},
                                                         .pushConstantBytes = sizeof(DemoParams)}),
          patternCompute(context, vk::ComputePipelineDesc{.shader = "demo/pattern.comp",
                                                          .pushConstantBytes = sizeof(DemoParams)}),
          blurCompute(context, vk::ComputePipelineDesc{.shader = "demo/blur.comp",
                                                       .pushConstantBytes = sizeof(DemoParams)}) {}

    vk::Sampler nearest;
    vk::Pipeline patternFragment;
    vk::Pipeline blurFragment;
    vk::Pipeline patternCompute;
    vk::Pipeline blurCompute;
};

DemoPasses::DemoPasses(vk::Context& context) : pipelines_(std::make_unique<Pipelines>(context)) {}
DemoPasses::~DemoPasses() = default;

fg::ImageHandle DemoPasses::addPattern(fg::FrameGraph& graph, uint32_t width, uint32_t height,
                                       fg::PassForm form, fg::ImageHandle target, float frequency,
                                       const std::string& name) {
    fg::ImageHandle written;
    Pipelines& p = *pipelines_;
    graph.addPass(name, form, [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
        const fg::ImageHandle image =
            target.valid()
                ? target
                : builder.create(name, {.width = width, .height = height, .format = kFormat});
        const DemoParams params{
            .size = {float(width), float(height)}, .axis = {0, 0}, .frequency = frequency};
        if (form == fg::PassForm::Fragment) {
            written = builder.writeColor(image, 0);
            return [&p, params](fg::PassContext& ctx) {
                p.patternFragment.bind(ctx.commandBuffer());
                p.patternFragment.pushConstants(ctx.commandBuffer(), params);
                vkCmdDraw(ctx.commandBuffer(), 3, 1, 0, 0);
            };
        }
        written = builder.write(image, fg::access::kStorageWriteCompute);
        return [&p, params, image, width, height](fg::PassContext& ctx) {
            vk::ShaderWrites writes(p.patternCompute);
            writes.storageImage("target", ctx.image(image).view);
            writes.bindAndPush(ctx.commandBuffer());
            p.patternCompute.pushConstants(ctx.commandBuffer(), params);
            p.patternCompute.dispatchCovering(ctx.commandBuffer(), width, height);
        };
    });
    return written;
}

fg::ImageHandle DemoPasses::addBlur(fg::FrameGraph& graph, fg::ImageHandle source, uint32_t width,
                                    uint32_t height, BlurAxis axis, fg::PassForm form,
                                    fg::ImageHandle target, float sigma) {
    fg::ImageHandle written;
    Pipelines& p = *pipelines_;
    const char* suffix = axis == BlurAxis::X ? "x" : "y";
    graph.addPass(
        fmt::format("blur-{}", suffix), form, [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
            const fg::ImageHandle image =
                target.valid()
                    ? target
                    : builder.create(fmt::format("blurred-{}", suffix),
                                     {.width = width, .height = height, .format = kFormat});
            const DemoParams params{
                .size = {float(width), float(height)},
                .axis = {axis == BlurAxis::X ? 1.0f : 0.0f, axis == BlurAxis::Y ? 1.0f : 0.0f},
                .sigma = sigma};
            if (form == fg::PassForm::Fragment) {
                builder.read(source, fg::access::kSampledFragment);
                written = builder.writeColor(image, 0);
                return [&p, params, source](fg::PassContext& ctx) {
                    vk::ShaderWrites writes(p.blurFragment);
                    writes.sampled("source", ctx.image(source).view, p.nearest.handle());
                    writes.bindAndPush(ctx.commandBuffer());
                    p.blurFragment.pushConstants(ctx.commandBuffer(), params);
                    vkCmdDraw(ctx.commandBuffer(), 3, 1, 0, 0);
                };
            }
            builder.read(source, fg::access::kSampledCompute);
            written = builder.write(image, fg::access::kStorageWriteCompute);
            return [&p, params, source, image, width, height](fg::PassContext& ctx) {
                vk::ShaderWrites writes(p.blurCompute);
                writes.sampled("source", ctx.image(source).view, p.nearest.handle());
                writes.storageImage("target", ctx.image(image).view);
                writes.bindAndPush(ctx.commandBuffer());
                p.blurCompute.pushConstants(ctx.commandBuffer(), params);
                p.blurCompute.dispatchCovering(ctx.commandBuffer(), width, height);
            };
        });
    return written;
}

}  // namespace vs::passes
