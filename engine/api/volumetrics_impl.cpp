#include "api/volumetrics_impl.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>

#include "api/host_light.hpp"
#include "api/host_view.hpp"
#include "core/error.hpp"
#include "dx9/profile.hpp"
#include "effect/effect_detection.hpp"
#include "effect/volumetrics.hpp"
#include "passes/frame_uniforms.hpp"
#include "passes/host_io/host_io_passes.hpp"
#include "passes/host_io/host_shadow_coverage.hpp"
#include "passes/shadow_map/shadow_map_pass.hpp"
#include "scene/scene_validation.hpp"

namespace vs::api {

namespace {

using volshadow::OutputMode;

constexpr VkBufferUsageFlags kUniform = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;

// How the host hands an input over: in its layout, its writes visible to the shader stages
// that may sample it (fragment and compute passes alike).
fg::Access hostRead(VkImageLayout layout) {
    return {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, layout, "host-input"};
}

// A fragment pass's read of a host input, in the host's layout.
fg::Access fragmentRead(VkImageLayout layout) {
    return {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, layout,
            "sampled-fragment"};
}

// A host's binding of an image of `desc`: image and view, and a view of each subresource
// when it has several.
void checkBinding(const volshadow::ImageBinding& binding, const fg::ImageDesc& desc,
                  const std::string& field) {
    if (binding.image == VK_NULL_HANDLE || binding.view == VK_NULL_HANDLE) {
        failField(field, "VK_NULL_HANDLE", "this frame's inputs need it (image and view)");
    }
    const size_t subresources = size_t(desc.layers) * desc.mipLevels;
    if (subresources > 1) {
        if (binding.subresourceViews.size() != subresources) {
            failField(field + ".subresourceViews", binding.subresourceViews.size(),
                      "the image has {} layers and {} levels: bind a 2D view of each", desc.layers,
                      desc.mipLevels);
        }
        for (VkImageView v : binding.subresourceViews) {
            if (v == VK_NULL_HANDLE) {
                failField(field + ".subresourceViews", "VK_NULL_HANDLE", "a view is missing");
            }
        }
    }
}

std::optional<scene::Medium> sceneMedium(const std::optional<volshadow::MediumInput>& in) {
    if (!in) {
        return std::nullopt;
    }
    scene::Medium m;
    m.sigmaS = glm::dvec3(in->sigmaS[0], in->sigmaS[1], in->sigmaS[2]);
    m.sigmaA = glm::dvec3(in->sigmaA[0], in->sigmaA[1], in->sigmaA[2]);
    m.g = in->g;
    if (const scene::Problem p = scene::nonNegativeProblem(m.sigmaS, "sigmaS")) {
        failField("medium.sigmaS", scene::formatVec3(m.sigmaS), "{}", *p);
    }
    if (const scene::Problem p = scene::nonNegativeProblem(m.sigmaA, "sigmaA")) {
        failField("medium.sigmaA", scene::formatVec3(m.sigmaA), "{}", *p);
    }
    if (const scene::Problem p = scene::phaseGProblem(m.g)) {
        failField("medium.g", m.g, "{}", *p);
    }
    return m;
}

scene::Bounds sceneBounds(const std::optional<volshadow::BoundsInput>& in) {
    if (!in) {
        return {};
    }
    const glm::dvec3 lo(in->min[0], in->min[1], in->min[2]);
    const glm::dvec3 hi(in->max[0], in->max[1], in->max[2]);
    for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(lo[a]) || !std::isfinite(hi[a])) {
            failField("sceneBounds", scene::formatVec3(std::isfinite(lo[a]) ? hi : lo),
                      "is not finite");
        }
        if (lo[a] > hi[a]) {
            failField("sceneBounds.max", scene::formatVec3(hi), "is below min {} in component {}",
                      scene::formatVec3(lo), a);
        }
    }
    return {.min = lo, .max = hi, .empty = false};
}

void checkSettings(const volshadow::Settings& s) {
    if (s.raymarch.steps == 0 || s.raymarch.steps > 16384) {
        failField("settings.raymarch.steps", s.raymarch.steps, "must be between 1 and 16384");
    }
    if (s.method == volshadow::Method::Minmax) {
        minmax::validateMinmaxSettings(s.minmax);
    }
}

void checkOutput(const volshadow::OutputDesc& o) {
    if (o.mode == OutputMode::Images) {
        if (o.format != VK_FORMAT_R16G16B16A16_SFLOAT &&
            o.format != VK_FORMAT_R32G32B32A32_SFLOAT) {
            failField("output.format", int(o.format),
                      "OutputMode::Images writes R16G16B16A16_SFLOAT or R32G32B32A32_SFLOAT");
        }
        if (o.finalLayout == VK_IMAGE_LAYOUT_UNDEFINED ||
            o.finalLayout == VK_IMAGE_LAYOUT_PREINITIALIZED) {
            failField("output.finalLayout", int(o.finalLayout), "must be a layout to read in");
        }
        return;
    }
    if (!dx9::isColorFormatAllowed(o.format) || o.format == VK_FORMAT_R32_SFLOAT ||
        o.format == VK_FORMAT_R32G32_SFLOAT || o.format == VK_FORMAT_R32G32B32A32_SFLOAT) {
        failField("output.format", int(o.format),
                  "OutputMode::CompositeIntoColor blends into the target: RGBA8 (UNORM or SRGB) "
                  "or a 16-bit float format (a DX9-class part cannot blend 32-bit float)");
    }
}

// Whether a slot's copy of the host's shadow map, resampled from `before`, still holds for
// `now`: the host says the map is the same version, and nothing that shapes the copy moved.
bool shadowCopyHolds(const volshadow::FrameInputs& before, const volshadow::FrameInputs& now) {
    const volshadow::ShadowMapInput& a = before.shadowMap;
    const volshadow::ShadowMapInput& b = now.shadowMap;
    const volshadow::LightInput& la = before.light;
    const volshadow::LightInput& lb = now.light;
    return b.contentVersion != 0 && a.contentVersion == b.contentVersion && a.kind == b.kind &&
           a.format == b.format && a.size == b.size && a.convention == b.convention &&
           a.viewProjection == b.viewProjection && a.layout == b.layout && la.type == lb.type &&
           la.position == lb.position && la.direction == lb.direction && la.up == lb.up &&
           la.outerConeAngle == lb.outerConeAngle;
}

fg::PhysicalImage placeholder(const fg::ImageDesc& desc) {
    fg::PhysicalImage image;
    image.desc = desc;
    return image;
}

}  // namespace

VolumetricsImpl::Slot::Slot(vk::Context& context)
    : frameUniforms(context, sizeof(passes::FrameUniforms), kUniform),
      hostShadowUniforms(context, sizeof(passes::HostShadowParams), kUniform),
      pool(context) {}

VolumetricsImpl::VolumetricsImpl(const volshadow::VolumetricsCreateInfo& info)
    : context_(vk::HostDevice{.instance = info.device.instance,
                              .physicalDevice = info.device.physicalDevice,
                              .device = info.device.device,
                              .queue = info.device.queue,
                              .queueFamily = info.device.queueFamily,
                              .allocator = info.device.allocator,
                              .enabledExtensions = info.device.enabledExtensions,
                              .enabledFeatures = info.device.enabledFeatures}),
      pipelines_(context_),
      nearest_(context_, false),
      linear_(context_, true) {
    if (info.framesInFlight < 1 || info.framesInFlight > 16) {
        failField("framesInFlight", info.framesInFlight, "must be between 1 and 16");
    }
    for (uint32_t i = 0; i < info.framesInFlight; ++i) {
        slots_.push_back(std::make_unique<Slot>(context_));
    }
}

VolumetricsImpl::~VolumetricsImpl() = default;

VolumetricsImpl::Slot& VolumetricsImpl::slotFor(uint32_t index, const char* call) const {
    if (index >= slots_.size()) {
        failField(fmt::format("{}: slot", call), index, "not below framesInFlight = {}",
                  slots_.size());
    }
    return *slots_[index];
}

void VolumetricsImpl::update(uint32_t index, const volshadow::FrameInputs& inputs) {
    const auto start = std::chrono::steady_clock::now();
    Slot& slot = slotFor(index, "update");
    slot.updated = false;
    const HostView view = hostView(inputs.camera, inputs.depth);
    const HostLight light = hostLight(inputs.light, inputs.shadowMap, inputs.camera.zFar);
    const std::optional<scene::Medium> medium = sceneMedium(inputs.medium);
    const scene::Bounds bounds = sceneBounds(inputs.sceneBounds);
    checkSettings(inputs.settings);
    checkOutput(inputs.output);
    if (inputs.shadowMap.present &&
        !(inputs.shadowMap.layout == VK_IMAGE_LAYOUT_GENERAL ||
          inputs.shadowMap.layout == inputs.depth.layout ||
          inputs.shadowMap.layout == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL ||
          inputs.shadowMap.layout == VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL ||
          inputs.shadowMap.layout == VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL)) {
        failField("shadowMap.layout", int(inputs.shadowMap.layout),
                  "not a layout shaders can sample in");
    }

    const uint32_t width = inputs.depth.width;
    const uint32_t height = inputs.depth.height;
    slot.inputs = inputs;
    slot.volume = scene::Scene{};
    slot.volume.source = "FrameInputs";
    slot.volume.camera = view.camera;
    slot.volume.light = light.light;
    slot.volume.medium = medium;
    slot.volume.bounds = bounds;

    const passes::FrameUniforms uniforms =
        passes::makeFrameUniforms(slot.volume, light.projection, width, height, light.shadowSize,
                                  inputs.settings.raymarch.steps);
    std::memcpy(slot.frameUniforms.mapped(), &uniforms, sizeof(uniforms));
    std::memcpy(slot.hostShadowUniforms.mapped(), &light.shadow, sizeof(light.shadow));

    slot.resources = std::make_unique<passes::PassResources>(
        passes::PassResources{.pipelines = pipelines_,
                              .nearest = nearest_.handle(),
                              .linear = linear_.handle(),
                              .frameUniforms = slot.frameUniforms.handle(),
                              .frameUniformBytes = sizeof(passes::FrameUniforms),
                              .scene = slot.volume,
                              .shadowed = light.shadowed,
                              .lightTexture = inputs.light.projectorTexture});
    const bool minmaxMethod = inputs.settings.method == volshadow::Method::Minmax;
    // A medium that only absorbs needs no scattering pass (effect_detection.hpp).
    const bool scattering = medium && effect::scatters(*medium);
    slot.minmaxFrame = minmaxMethod && scattering;
    if (slot.minmaxFrame) {
        if (!slot.minmax) {
            slot.minmax = std::make_unique<passes::MinmaxState>(context_);
        }
        slot.minmax->prepare(slot.volume, width, height, inputs.settings.minmax, tables_);
    }

    // The graph of the frame, on placeholders for the host's images: record() and plan()
    // put the images of the frame behind them.
    slot.graph = std::make_unique<fg::FrameGraph>();
    fg::FrameGraph& graph = *slot.graph;
    Imports& imports = slot.imports;
    imports = {};
    const auto import = [&graph](const char* name, const fg::ImageDesc& desc,
                                 const fg::Access& initial, const fg::Access& final) {
        return Import{graph.importImage(name, placeholder(desc), initial, final), desc};
    };
    imports.depth =
        import("host-depth", {.width = width, .height = height, .format = inputs.depth.format},
               hostRead(inputs.depth.layout), hostRead(inputs.depth.layout));
    const fg::ImageHandle surface =
        passes::addHostDepthPass(graph, *slot.resources, width, height, imports.depth.handle,
                                 fragmentRead(inputs.depth.layout), view.depth);
    fg::ImageHandle shadowMap;
    bool shadowResampled = false;
    if (light.shadowed) {
        const fg::ImageDesc hostDesc{.width = inputs.shadowMap.size,
                                     .height = inputs.shadowMap.size,
                                     .format = inputs.shadowMap.format,
                                     .layers = light.layered ? 6u : 1u};
        const fg::Access handedOver = hostRead(inputs.shadowMap.layout);
        imports.shadowMap = import("host-shadow-map", hostDesc, handedOver, handedOver);
        const fg::ImageDesc mapDesc = passes::shadowMapDesc(light.projection, light.shadowSize);
        if (!slot.shadowMap || !(slot.shadowMap->desc() == mapDesc)) {
            slot.shadowMap = std::make_unique<vk::Image>(
                context_, mapDesc,
                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
            slot.shadowSource.reset();
        }
        if (slot.shadowSource && shadowCopyHolds(*slot.shadowSource, inputs)) {
            // The slot's copy is of this very map: sampled as the last frame left it.
            shadowMap =
                graph.importImage("shadow-map", slot.shadowMap->physical(),
                                  fg::access::kSampledFragment, fg::access::kSampledFragment);
        } else {
            // Written whole, so its previous content is discarded.
            const fg::ImageHandle target =
                graph.importImage("shadow-map", slot.shadowMap->physical(), fg::access::kNone,
                                  fg::access::kSampledFragment);
            shadowMap = passes::addHostShadowPasses(
                graph, *slot.resources, light.projection, light.shadowSize,
                imports.shadowMap.handle, fragmentRead(inputs.shadowMap.layout),
                light.layered ? passes::hostLayersOfEachFace(
                                    light.shadow, 6, light.projection.origin, light.shadowSize)
                              : std::array<uint32_t, 6>{1, 1, 1, 1, 1, 1},
                slot.hostShadowUniforms.handle(), target);
            slot.shadowSource = inputs;
            shadowResampled = true;
        }
    } else {
        slot.shadowSource.reset();
    }
    fg::ImageHandle scatter;
    if (scattering) {
        const effect::VolumetricsInputs volumetrics{
            .width = width,
            .height = height,
            .form = inputs.settings.path,
            .surfaceDistance = surface,
            .shadowMap = shadowMap,
            .minmax = slot.minmaxFrame ? slot.minmax.get() : nullptr,
            // No shadow map handed in: nothing casts a shadow, each ray lit over its length.
            .unshadowed = !light.shadowed};
        scatter = effect::addVolumetrics(graph, *slot.resources, volumetrics);
    }
    const fg::ImageDesc outputDesc{
        .width = width, .height = height, .format = inputs.output.format};
    if (inputs.output.mode == OutputMode::Images) {
        const fg::Access written{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE,
                                 inputs.output.finalLayout, "host-output"};
        imports.scatter = import("host-scatter", outputDesc, fg::access::kNone, written);
        imports.transmittance =
            import("host-transmittance", outputDesc, fg::access::kNone, written);
        const passes::ScatterAlpha alpha = !inputs.output.statusInScatterAlpha
                                               ? passes::ScatterAlpha::One
                                           : minmaxMethod ? passes::ScatterAlpha::Status
                                                          : passes::ScatterAlpha::Marched;
        passes::addHostOutputPass(graph, *slot.resources, scatter, surface, imports.scatter.handle,
                                  imports.transmittance.handle, inputs.output.format, view.flipRows,
                                  alpha);
    } else if (medium) {
        imports.color = import("host-color", outputDesc, fg::access::kColorAttachment,
                               fg::access::kColorAttachment);
        passes::addHostCompositePass(graph, *slot.resources, scatter, surface, imports.color.handle,
                                     inputs.output.format, view.flipRows);
    }
    graph.compile();

    slot.report = {};
    slot.report.passes = graph.orderedPasses();
    slot.report.shadowMapResampled = shadowResampled;
    if (slot.minmaxFrame) {
        const passes::MinmaxCpuFrame& frame = slot.minmax->frame();
        if (const minmax::ScatteringTables* tables = frame.tables()) {
            slot.report.svdTerms = tables->terms;
            slot.report.svdResidual = tables->maxResidual;
            slot.report.tablesRecomputed = frame.tablesComputed;
            slot.report.tablesUploaded = slot.minmax->uploadPending();
        }
    }
    slot.report.updateCpuMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    slot.updated = true;
}

void VolumetricsImpl::record(VkCommandBuffer commandBuffer, uint32_t index,
                             const volshadow::FrameImages& images) {
    Slot& slot = slotFor(index, "record");
    if (!slot.updated) {
        failField("record: slot", index, "has no frame: call update() for it first");
    }
    if (commandBuffer == VK_NULL_HANDLE) {
        failField("record: commandBuffer", "VK_NULL_HANDLE", "must be a recording command buffer");
    }
    fg::FrameGraph& graph = *slot.graph;
    const auto bind = [&graph](const Import& import, const volshadow::ImageBinding& binding,
                               const char* field) {
        if (!import.handle.valid()) {
            return;
        }
        checkBinding(binding, import.desc, field);
        graph.rebindImport(import.handle,
                           {binding.image, binding.view, import.desc, binding.subresourceViews});
    };
    bind(slot.imports.depth, images.depth, "images.depth");
    bind(slot.imports.shadowMap, images.shadowMap, "images.shadowMap");
    bind(slot.imports.scatter, images.scatter, "images.scatter");
    bind(slot.imports.transmittance, images.transmittance, "images.transmittance");
    bind(slot.imports.color, images.color, "images.color");
    fg::VulkanBackend backend(commandBuffer, slot.pool, nullptr);
    graph.execute(backend);
}

volshadow::FramePlan VolumetricsImpl::plan(uint32_t index) const {
    Slot& slot = slotFor(index, "plan");
    if (!slot.updated) {
        failField("plan: slot", index, "has no frame: call update() for it first");
    }
    const fg::PlanDescription described = slot.graph->describePlan();
    const Imports& imports = slot.imports;
    const auto roleOf = [&imports](const fg::PlanDescription::Resource& r) {
        using volshadow::ResourceRole;
        if (!r.imported) {
            return ResourceRole::Intermediate;
        }
        for (const Import* input : {&imports.depth, &imports.shadowMap}) {
            if (input->handle.valid() && input->handle.id == r.id) {
                return ResourceRole::Input;
            }
        }
        for (const Import* output : {&imports.scatter, &imports.transmittance, &imports.color}) {
            if (output->handle.valid() && output->handle.id == r.id) {
                return ResourceRole::Output;
            }
        }
        return ResourceRole::Persistent;
    };
    volshadow::FramePlan out;
    // What each pass's record needs of every resource: the host binds all but the persistent.
    auto own = std::make_shared<std::vector<std::optional<fg::PhysicalImage>>>();
    auto descs = std::make_shared<std::vector<fg::ImageDesc>>();
    for (const fg::PlanDescription::Resource& r : described.resources) {
        const volshadow::ResourceRole role = roleOf(r);
        const bool persistent = role == volshadow::ResourceRole::Persistent;
        out.resources.push_back({.name = r.name,
                                 .role = role,
                                 .format = r.desc.format,
                                 .width = r.desc.width,
                                 .height = r.desc.height,
                                 .layers = r.desc.layers,
                                 .mipLevels = r.desc.mipLevels,
                                 .cube = r.desc.cube,
                                 .usage = r.usage,
                                 .image = persistent ? r.physical.image : VK_NULL_HANDLE,
                                 .initial = {r.initial.stage, r.initial.access, r.initial.layout},
                                 .final = {r.final.stage, r.final.access, r.final.layout}});
        own->push_back(persistent ? std::optional(r.physical) : std::nullopt);
        descs->push_back(r.desc);
    }
    for (size_t position = 0; position < described.passes.size(); ++position) {
        const fg::PlanDescription::Pass& pass = described.passes[position];
        volshadow::PassDescription d{
            .name = pass.name, .form = pass.form, .uses = {}, .record = {}};
        for (const fg::PlanDescription::Use& use : pass.uses) {
            d.uses.push_back(
                {use.resource, use.access.stage, use.access.access, use.access.layout, use.write});
        }
        Slot* target = &slot;
        d.record = [target, position, own, descs, name = pass.name](
                       VkCommandBuffer cmd, std::span<const volshadow::ImageBinding> bindings) {
            if (bindings.size() != own->size()) {
                failField(fmt::format("pass \"{}\": bindings", name), bindings.size(),
                          "the plan has {} resources; bind one image per resource", own->size());
            }
            std::vector<fg::PhysicalImage> physical;
            for (size_t i = 0; i < own->size(); ++i) {
                if ((*own)[i]) {
                    physical.push_back(*(*own)[i]);
                    continue;
                }
                checkBinding(bindings[i], (*descs)[i],
                             fmt::format("pass \"{}\": bindings[{}]", name, i));
                physical.push_back({bindings[i].image, bindings[i].view, (*descs)[i],
                                    bindings[i].subresourceViews});
            }
            fg::VulkanBackend backend(cmd, target->pool, nullptr);
            target->graph->executePass(position, backend, physical);
        };
        out.passes.push_back(std::move(d));
    }
    return out;
}

volshadow::FrameReport VolumetricsImpl::report(uint32_t index) const {
    return slotFor(index, "report").report;
}

}  // namespace vs::api

namespace volshadow {

std::unique_ptr<Volumetrics> Volumetrics::create(const VolumetricsCreateInfo& info) {
    return std::make_unique<vs::api::VolumetricsImpl>(info);
}

}  // namespace volshadow
