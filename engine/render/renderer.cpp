#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>

#include "core/error.hpp"
#include "effect/effect_detection.hpp"
#include "effect/volumetrics.hpp"
#include "fg/vulkan_backend.hpp"
#include "passes/camera/camera_pass.hpp"
#include "passes/composite/composite_pass.hpp"
#include "passes/frame_uniforms.hpp"
#include "passes/gpu_scene.hpp"
#include "passes/shadow_map/shadow_map_pass.hpp"
#include "passes/tonemap/tonemap_pass.hpp"
#include "render/incremental_frame.hpp"
#include "render/reference_frame.hpp"
#include "scene/light_projection.hpp"
#include "vk/buffer.hpp"
#include "vk/context.hpp"
#include "vk/image.hpp"
#include "vk/pipeline_library.hpp"

namespace vs::render {

namespace {

constexpr VkImageUsageFlags kOutputUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                           VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

FloatImage rgbFromRgba(const std::vector<float>& rgba, uint32_t width, uint32_t height) {
    FloatImage image = FloatImage::make(width, height, {"R", "G", "B"});
    for (size_t i = 0; i < size_t(width) * height; ++i) {
        for (size_t c = 0; c < 3; ++c) {
            image.data[i * 3 + c] = rgba[i * 4 + c];
        }
    }
    return image;
}

/// Median per pass over several frames (passes keep their order).
std::vector<vk::PassTime> medianTimes(const std::vector<std::vector<vk::PassTime>>& frames) {
    std::vector<vk::PassTime> out;
    if (frames.empty()) {
        return out;
    }
    for (size_t p = 0; p < frames.front().size(); ++p) {
        std::vector<double> ms;
        for (const std::vector<vk::PassTime>& frame : frames) {
            ms.push_back(frame.at(p).ms);
        }
        std::sort(ms.begin(), ms.end());
        out.push_back({frames.front()[p].name, ms[ms.size() / 2]});
    }
    return out;
}

}  // namespace

struct Renderer::Impl {
    Impl(vk::Context& c, const scene::Scene& s)
        : context(c),
          scene(s),
          projection(scene::makeLightProjection(s)),
          gpuScene(c, s),
          pipelines(c),
          nearest(c, false),
          linear(c, true),
          frameBuffer(c, sizeof(passes::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT),
          pool(c),
          resources{.pipelines = pipelines,
                    .nearest = nearest.handle(),
                    .linear = linear.handle(),
                    .frameUniforms = frameBuffer.handle(),
                    .frameUniformBytes = sizeof(passes::FrameUniforms),
                    .scene = s,
                    .shadowed = s.hasGeometry(),
                    .lightTexture = gpuScene.lightTexture(),
                    .geometry = &gpuScene},
          casters(s) {}

    /// What this frame simulates. The CPU methods keep every effect: they are the references,
    /// and read the shadow map back whenever there is geometry.
    effect::Effects frameEffects(const RenderSettings& settings) const {
        if (settings.cullEffects && !runsOnCpu(settings.method)) {
            return effect::detectEffects(scene, casters,
                                         double(settings.width) / double(settings.height));
        }
        return {.scattering = scene.medium.has_value(), .shadows = scene.hasGeometry()};
    }

    /// Images the frame writes that the caller reads back afterwards.
    struct Outputs {
        std::unique_ptr<vk::Image> aov;
        std::unique_ptr<vk::Image> shadowMap;
        std::unique_ptr<vk::Image> surfaceDistance;
        std::unique_ptr<vk::Image> surfaceRadiance;
        std::unique_ptr<vk::Image> display;
        std::unique_ptr<vk::Image> scatter;  ///< minmax: read back for its counts
        /// RenderSettings::readIntermediates: a buffer per image, made when recorded.
        struct Copy {
            std::unique_ptr<vk::Buffer> buffer;
            fg::ImageDesc desc;
        };
        std::map<std::string, Copy> intermediates;
    };

    /// A transfer pass that copies every layer of `image` into outputs.intermediates[name].
    static void addReadBack(fg::FrameGraph& graph, vk::Context& context, Outputs& outputs,
                            const std::string& name, fg::ImageHandle image) {
        if (!image.valid()) {
            return;
        }
        graph.addPass(
            "read back " + name, fg::PassForm::Transfer, [&](fg::PassBuilder& b) -> fg::ExecuteFn {
                b.read(image, fg::access::kTransferSrc);
                b.sideEffect();
                return [&context, &outputs, name, image](fg::PassContext& ctx) {
                    const fg::PhysicalImage& physical = ctx.image(image);
                    const fg::ImageDesc& desc = physical.desc;
                    const uint32_t channels = vk::texelSize(desc.format) / 4;  // 32-bit floats
                    Outputs::Copy& copy = outputs.intermediates[name];
                    copy.desc = desc;
                    copy.buffer =
                        std::make_unique<vk::Buffer>(context,
                                                     VkDeviceSize(desc.width) * desc.height *
                                                         desc.layers * channels * sizeof(float),
                                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT);
                    VkBufferImageCopy region{};
                    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, desc.layers};
                    region.imageExtent = {desc.width, desc.height, 1};
                    vkCmdCopyImageToBuffer(ctx.commandBuffer(), physical.image,
                                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                           copy.buffer->handle(), 1, &region);
                };
            });
    }

    static bool wantsDisplay(const RenderSettings& s) {
        return s.display && s.aov == Aov::Final && !runsOnCpu(s.method);
    }

    void writeUniforms(const RenderSettings& settings) {
        const passes::FrameUniforms uniforms =
            passes::makeFrameUniforms(scene, projection, settings.width, settings.height,
                                      settings.shadowSize, settings.steps);
        std::memcpy(frameBuffer.mapped(), &uniforms, sizeof(uniforms));
    }

    /// Builds the frame into `graph`. The GPU methods read back the requested AOV; the CPU
    /// methods read back the shadow map and the surface distances.
    void buildFrame(fg::FrameGraph& graph, const RenderSettings& settings, Outputs& outputs) {
        const uint32_t w = settings.width;
        const uint32_t h = settings.height;
        const bool cpuMethod = runsOnCpu(settings.method);
        const effect::Effects effects = frameEffects(settings);
        resources.shadowed = effects.shadows;
        resources.geometrySettings = settings.geometry;
        // The min-max state is kept for the next frame, but only a min-max frame reads it.
        minmaxFrame = false;
        const fg::Access& readable = fg::access::kTransferSrc;

        fg::ImageHandle shadowTarget;
        passes::CameraOutputs cameraTargets;
        fg::ImageHandle aovTarget;
        if (cpuMethod) {
            if (scene.hasGeometry()) {
                outputs.shadowMap = std::make_unique<vk::Image>(
                    context, passes::shadowMapDesc(projection, settings.shadowSize), kOutputUsage);
                shadowTarget =
                    graph.importImage("shadow-map (read back)", outputs.shadowMap->physical(),
                                      fg::access::kNone, readable);
            }
            outputs.surfaceDistance = std::make_unique<vk::Image>(
                context, fg::ImageDesc{.width = w, .height = h, .format = VK_FORMAT_R32_SFLOAT},
                kOutputUsage);
            cameraTargets.surfaceDistance =
                graph.importImage("surface-distance (read back)",
                                  outputs.surfaceDistance->physical(), fg::access::kNone, readable);
            if (settings.aov == Aov::Final) {
                outputs.surfaceRadiance = std::make_unique<vk::Image>(
                    context, fg::ImageDesc{.width = w, .height = h}, kOutputUsage);
                cameraTargets.surfaceRadiance = graph.importImage(
                    "surface-radiance (read back)", outputs.surfaceRadiance->physical(),
                    fg::access::kNone, readable);
            }
        } else {
            outputs.aov = std::make_unique<vk::Image>(
                context, fg::ImageDesc{.width = w, .height = h}, kOutputUsage);
            aovTarget = graph.importImage(fmt::format("{} (read back)", toString(settings.aov)),
                                          outputs.aov->physical(), fg::access::kNone, readable);
        }

        fg::ImageHandle shadowMap;
        if (effects.shadows) {
            shadowMap = passes::addShadowMapPasses(graph, resources, projection,
                                                   settings.shadowSize, shadowTarget);
        }
        const passes::CameraOutputs camera =
            passes::addCameraPass(graph, resources, w, h, shadowMap, cameraTargets);
        if (settings.depthOnlyPasses && scene.hasGeometry()) {
            (void)passes::addCameraDepthPass(graph, resources, "depth-only camera", w, h, true);
            passes::addDepthOnlyLightPasses(graph, resources, projection, settings.shadowSize);
        }
        if (cpuMethod) {
            return;
        }

        fg::ImageHandle scatter;
        if (scene.medium && effects.scattering) {
            fg::ImageHandle scatterTarget =
                settings.aov == Aov::Scatter ? aovTarget : fg::ImageHandle{};
            if (settings.method == Method::Minmax) {
                if (!minmax) {
                    minmax = std::make_unique<passes::MinmaxState>(context);
                }
                minmax->prepare(scene, w, h, settings.minmax, tables);
                minmaxFrame = true;
                if (!scatterTarget.valid()) {
                    // Read back too: its alpha says which pixels hit the bound or were marched.
                    outputs.scatter = std::make_unique<vk::Image>(
                        context, fg::ImageDesc{.width = w, .height = h}, kOutputUsage);
                    scatterTarget =
                        graph.importImage("scatter (read back)", outputs.scatter->physical(),
                                          fg::access::kNone, readable);
                }
            }
            const effect::VolumetricsInputs inputs{
                .width = w,
                .height = h,
                .form = raymarchForm(settings),
                .minmaxForms = minmaxForms(settings),
                .surfaceDistance = camera.surfaceDistance,
                .shadowMap = shadowMap,
                .minmax = minmaxFrame ? minmax.get() : nullptr,
                .unshadowed = settings.cullEffects && !effects.shadows,
                .alwaysEpipolePass = !settings.cullEffects};
            passes::MinmaxIntermediates intermediates;
            effect::VolumetricsInputs withReadBack = inputs;
            if (settings.readIntermediates && minmaxFrame) {
                withReadBack.minmaxIntermediates = &intermediates;
            }
            scatter = effect::addVolumetrics(graph, resources, withReadBack, scatterTarget);
            if (withReadBack.minmaxIntermediates != nullptr) {
                addReadBack(graph, context, outputs, "shadow-map", shadowMap);
                addReadBack(graph, context, outputs, "rectified", intermediates.rectified);
                addReadBack(graph, context, outputs, "tree", intermediates.tree);
                addReadBack(graph, context, outputs, "rectified-T", intermediates.t);
                addReadBack(graph, context, outputs, "prefix", intermediates.prefix);
            }
        }
        fg::ImageHandle displayTarget;
        if (wantsDisplay(settings)) {
            outputs.display = std::make_unique<vk::Image>(
                context, fg::ImageDesc{.width = w, .height = h, .format = VK_FORMAT_R8G8B8A8_UNORM},
                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
            displayTarget = graph.importImage("display (read back)", outputs.display->physical(),
                                              fg::access::kNone, readable);
        }
        if (settings.aov != Aov::Scatter || !scene.medium) {
            const bool transmittance = settings.aov == Aov::Transmittance;
            const fg::ImageHandle composite = passes::addCompositePass(
                graph, resources, w, h, camera.surfaceRadiance, camera.surfaceDistance, scatter,
                transmittance ? passes::CompositeOutput::Transmittance
                              : passes::CompositeOutput::FinalRadiance,
                aovTarget);
            if (displayTarget.valid()) {
                (void)passes::addTonemapPass(graph, resources, w, h, composite, settings.exposure,
                                             displayTarget);
            }
        }
    }

    vk::Context& context;
    const scene::Scene& scene;
    scene::LightProjection projection;
    passes::GpuScene gpuScene;
    vk::PipelineLibrary pipelines;
    vk::Sampler nearest;
    vk::Sampler linear;
    vk::Buffer frameBuffer;
    fg::TransientPool pool;
    passes::PassResources resources;
    /// The min-max method's tables and state, kept across render() calls: a second frame
    /// with the same table inputs neither recomputes nor uploads them.
    passes::TableCache tables;
    std::unique_ptr<passes::MinmaxState> minmax;
    bool minmaxFrame = false;     ///< the frame last built is a min-max frame
    effect::CasterBoxes casters;  ///< of the scene's geometry, for each frame's shadow test
};

Renderer::Renderer(vk::Context& context, const scene::Scene& scene)
    : impl_(std::make_unique<Impl>(context, scene)) {}

Renderer::~Renderer() = default;

std::string Renderer::describeGraph(const RenderSettings& settings, bool dot) {
    validateSettings(settings);
    fg::FrameGraph graph;
    Impl::Outputs outputs;
    impl_->buildFrame(graph, settings, outputs);
    graph.compile();
    return dot ? graph.dumpDot() : graph.dumpText();
}

FrameResult Renderer::render(const RenderSettings& settings, uint32_t timedFrames,
                             const ProgressFn& progress) {
    validateSettings(settings);
    Impl& impl = *impl_;
    FrameResult result;
    // Without a medium nothing scatters and nothing is attenuated, and a medium that only
    // absorbs scatters nothing: no pass to run for those AOVs.
    const bool aovIsEmpty = settings.method != Method::Reference && settings.aov != Aov::Final &&
                            (!impl.scene.medium || (settings.aov == Aov::Scatter &&
                                                    !impl.frameEffects(settings).scattering));
    if (aovIsEmpty) {
        const float value = settings.aov == Aov::Transmittance ? 1.0f : 0.0f;
        result.image = FloatImage::make(settings.width, settings.height, {"R", "G", "B"}, value);
        return result;
    }

    const auto setupStart = std::chrono::steady_clock::now();
    impl.writeUniforms(settings);
    fg::FrameGraph graph;
    Impl::Outputs outputs;
    impl.buildFrame(graph, settings, outputs);
    graph.compile();
    result.setupMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - setupStart)
            .count();
    result.graphText = graph.dumpText();

    std::vector<std::vector<vk::PassTime>> frames;
    const uint32_t runs = timedFrames == 0 ? 1 : timedFrames + 1;
    for (uint32_t run = 0; run < runs; ++run) {
        std::vector<vk::PassTime> times =
            fg::runGraph(impl.context, graph, impl.pool, settings.passClock);
        // The first run of a timed series pays for pipeline JIT compilation: skip it.
        if (timedFrames == 0 || run > 0) {
            frames.push_back(std::move(times));
        }
    }
    result.passes = medianTimes(frames);

    for (const auto& [name, copy] : outputs.intermediates) {
        ReadBackImage& image = result.intermediates[name];
        image.width = copy.desc.width;
        image.height = copy.desc.height;
        image.layers = copy.desc.layers;
        image.channels = vk::texelSize(copy.desc.format) / 4;
        image.texels.resize(size_t(image.width) * image.height * image.layers * image.channels);
        std::memcpy(image.texels.data(), copy.buffer->mapped(),
                    image.texels.size() * sizeof(float));
    }
    const fg::Access& readable = fg::access::kTransferSrc;
    if (!runsOnCpu(settings.method)) {
        const std::vector<float> aov = vk::readbackFloats(impl.context, *outputs.aov, readable);
        result.image = rgbFromRgba(aov, settings.width, settings.height);
        if (impl.minmaxFrame && impl.scene.medium) {
            const std::vector<float> scatter =
                outputs.scatter ? vk::readbackFloats(impl.context, *outputs.scatter, readable)
                                : aov;
            MinmaxReport report;
            if (const minmax::ScatteringTables* tables = impl.minmax->frame().tables()) {
                report.terms = tables->terms;
                report.residual = tables->maxResidual;
            }
            report.pixels = size_t(settings.width) * settings.height;
            report.status.resize(report.pixels);
            for (size_t p = 0; p < report.pixels; ++p) {
                const float status = scatter[p * 4 + 3];  // 1 traversed, 2 bound hit, 0 marched
                report.status[p] = status > 1.5f ? 2 : status > 0.5f ? 1 : 0;
                report.boundHits += report.status[p] == 2 ? 1 : 0;
                report.marchedPixels += report.status[p] == 0 ? 1 : 0;
            }
            result.minmax = report;
        }
        if (outputs.display) {
            const std::vector<std::byte> rgba =
                vk::readbackImage(impl.context, *outputs.display, readable);
            result.display.resize(size_t(settings.width) * settings.height * 3);
            for (size_t p = 0; p < size_t(settings.width) * settings.height; ++p) {
                for (size_t c = 0; c < 3; ++c) {
                    result.display[p * 3 + c] = static_cast<uint8_t>(rgba[p * 4 + c]);
                }
            }
        }
        return result;
    }

    ReferenceInputs inputs{
        .scene = impl.scene,
        .projection = impl.projection,
        .settings = settings,
        .surfaceDistance = vk::readbackFloats(impl.context, *outputs.surfaceDistance, readable)};
    if (outputs.surfaceRadiance) {
        inputs.surfaceRadiance =
            vk::readbackFloats(impl.context, *outputs.surfaceRadiance, readable);
    }
    if (outputs.shadowMap) {
        for (uint32_t face = 0; face < impl.projection.faces; ++face) {
            const std::vector<float> texels =
                vk::readbackFloats(impl.context, *outputs.shadowMap, readable, 0, face);
            inputs.shadowMap.insert(inputs.shadowMap.end(), texels.begin(), texels.end());
        }
    }
    if (settings.method == Method::Incremental) {
        minmax::IncrementalStats stats;
        result.image = renderIncrementalFrame(inputs, runs, &stats);
        result.incremental = stats;
        return result;
    }
    double estimate = 0.0;
    result.image = renderReferenceFrame(inputs, progress, &estimate);
    result.referenceErrorEstimate = estimate;
    return result;
}

}  // namespace vs::render
