#include "passes/demo/demo_passes.hpp"

#include <fmt/format.h>

#include "vk/context.hpp"
#include "vk/pipeline.hpp"

namespace vs::passes {

namespace {

// Mirrors shaders/demo/params.glsl.
struct DemoParams {
    float size[2];
    float axis[2];
    float frequency;
    float sigma;
};

constexpr uint32_t kGroupSize = 8;
constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

uint32_t groups(uint32_t texels) {
    return (texels + kGroupSize - 1) / kGroupSize;
}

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
                                                         .bindings = {{0}},
                                                         .pushConstantBytes = sizeof(DemoParams)}),
          patternCompute(context,
                         vk::ComputePipelineDesc{.shader = "demo/pattern.comp",
                                                 .bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                                               VK_SHADER_STAGE_COMPUTE_BIT}},
                                                 .pushConstantBytes = sizeof(DemoParams)}),
          blurCompute(
              context,
              vk::ComputePipelineDesc{
                  .shader = "demo/blur.comp",
                  .bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                VK_SHADER_STAGE_COMPUTE_BIT},
                               {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}},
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
        const DemoParams params{{float(width), float(height)}, {0, 0}, frequency, 0};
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
            vk::DescriptorWrites writes;
            writes.storageImage(0, ctx.image(image).view);
            p.patternCompute.bind(ctx.commandBuffer());
            p.patternCompute.push(ctx.commandBuffer(), writes);
            p.patternCompute.pushConstants(ctx.commandBuffer(), params);
            vkCmdDispatch(ctx.commandBuffer(), groups(width), groups(height), 1);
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
                {float(width), float(height)},
                {axis == BlurAxis::X ? 1.0f : 0.0f, axis == BlurAxis::Y ? 1.0f : 0.0f},
                0,
                sigma};
            if (form == fg::PassForm::Fragment) {
                builder.read(source, fg::access::kSampledFragment);
                written = builder.writeColor(image, 0);
                return [&p, params, source](fg::PassContext& ctx) {
                    vk::DescriptorWrites writes;
                    writes.sampled(0, ctx.image(source).view, p.nearest.handle());
                    p.blurFragment.bind(ctx.commandBuffer());
                    p.blurFragment.push(ctx.commandBuffer(), writes);
                    p.blurFragment.pushConstants(ctx.commandBuffer(), params);
                    vkCmdDraw(ctx.commandBuffer(), 3, 1, 0, 0);
                };
            }
            builder.read(source, fg::access::kSampledCompute);
            written = builder.write(image, fg::access::kStorageWriteCompute);
            return [&p, params, source, image, width, height](fg::PassContext& ctx) {
                vk::DescriptorWrites writes;
                writes.sampled(0, ctx.image(source).view, p.nearest.handle());
                writes.storageImage(1, ctx.image(image).view);
                p.blurCompute.bind(ctx.commandBuffer());
                p.blurCompute.push(ctx.commandBuffer(), writes);
                p.blurCompute.pushConstants(ctx.commandBuffer(), params);
                vkCmdDispatch(ctx.commandBuffer(), groups(width), groups(height), 1);
            };
        });
    return written;
}

}  // namespace vs::passes
