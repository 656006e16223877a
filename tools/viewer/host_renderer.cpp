#include "viewer/host_renderer.hpp"

#include <chrono>
#include <cstring>
#include <map>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"
#include "fg/vulkan_backend.hpp"
#include "passes/camera/camera_pass.hpp"
#include "passes/frame_uniforms.hpp"
#include "passes/gpu_scene.hpp"
#include "passes/pass_resources.hpp"
#include "passes/shadow_map/shadow_map_pass.hpp"
#include "scene/light_projection.hpp"
#include "viewer/display_pass.hpp"
#include "viewer/plan_passes.hpp"
#include "vk/buffer.hpp"
#include "vk/context.hpp"
#include "vk/device_requirements.hpp"
#include "vk/image.hpp"
#include "vk/pipeline_library.hpp"
#include "volshadow/volshadow.hpp"

namespace vs::viewer {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

constexpr VkImageUsageFlags kRendered =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;

// Slots of a frame slot's own images in its pool.
enum ImageSlot : uint32_t { kSurfaceRadiance, kSurfaceDistance, kScatter, kTransmittance, kLinear };

// How the viewer hands its images to volshadow: sampled by fragment or compute passes.
const fg::Access kHandedOver{
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, "handed-over"};
// The overlay's render pass loads and stores the picture.
const fg::Access kOverlay{
    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, "overlay"};

volshadow::Mat4 toArray(const glm::dmat4& m) {
    volshadow::Mat4 out{};
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            out[size_t(c * 4 + r)] = float(m[c][r]);
        }
    }
    return out;
}

volshadow::Vec3 toArray(const glm::dvec3& v) {
    return {float(v.x), float(v.y), float(v.z)};
}

// Standard-Z Vulkan perspective (y down), as the camera pass rasterises with.
glm::dmat4 projectionOf(const scene::Camera& camera, double aspect) {
    const double t = std::tan(camera.yfov / 2.0);
    const double n = camera.znear;
    const double f = camera.zfar;
    glm::dmat4 p(0.0);
    p[0][0] = 1.0 / (aspect * t);
    p[1][1] = -1.0 / t;
    p[2][2] = f / (n - f);
    p[2][3] = -1.0;
    p[3][2] = n * f / (n - f);
    return p;
}

bool bgra(VkFormat format) {
    return format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB;
}

// Copies `image` (in TRANSFER_SRC_OPTIMAL) into `buffer` and makes the copy visible to the host.
void copyBack(VkCommandBuffer cmd, const fg::PhysicalImage& image, VkBuffer buffer) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {image.desc.width, image.desc.height, 1};
    vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1,
                           &region);
    VkBufferMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.buffer = buffer;
    barrier.size = VK_WHOLE_SIZE;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.bufferMemoryBarrierCount = 1;
    dependency.pBufferMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dependency);
}

}  // namespace

struct HostRenderer::Impl {
    struct Slot {
        Slot(vk::Context& context, Impl& owner)
            : frameUniforms(context, sizeof(passes::FrameUniforms),
                            VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT),
              images(context),
              transients(context),
              plan(context),
              timer(context, 128),
              resources{.pipelines = owner.pipelines,
                        .nearest = owner.nearest.handle(),
                        .linear = owner.linear.handle(),
                        .frameUniforms = frameUniforms.handle(),
                        .frameUniformBytes = sizeof(passes::FrameUniforms),
                        .scene = volume,
                        .shadowed = owner.scene.hasGeometry(),
                        .lightTexture = owner.gpuScene.lightTexture(),
                        .geometry = &owner.gpuScene} {}

        scene::Scene volume;  ///< the frame's camera, light and medium (no geometry)
        vk::Buffer frameUniforms;
        fg::TransientPool images;      ///< the slot's own images (ImageSlot)
        fg::TransientPool transients;  ///< the graph's transients (depth buffers)
        PlanFrame plan;
        vk::GpuTimer timer;
        passes::PassResources resources;
        std::unique_ptr<fg::FrameGraph> graph;
        std::string shape;  ///< what `graph` was built for
        fg::ImageHandle target;
        std::function<void(VkCommandBuffer, const fg::PhysicalImage&)> overlay;
        std::unique_ptr<vk::Buffer> displayBytes, linearBytes;
        uint32_t readWidth = 0, readHeight = 0;
        bool readBgra = false;
        bool readBack = false;
    };

    Impl(vk::Context& c, const scene::Scene& s, uint32_t framesInFlight)
        : context(c),
          scene(s),
          gpuScene(c, s),
          pipelines(c),
          nearest(c, false),
          linear(c, true),
          volumetrics(volshadow::Volumetrics::create(
              {.device = {.instance = c.instance(),
                          .physicalDevice = c.physicalDevice(),
                          .device = c.device(),
                          .queue = c.queue(),
                          .queueFamily = c.queueFamily(),
                          .allocator = c.allocator(),
                          .enabledExtensions = c.enabledDeviceExtensions(),
                          .enabledFeatures = &features.features},
               .framesInFlight = framesInFlight})) {
        for (uint32_t i = 0; i < framesInFlight; ++i) {
            slots.push_back(std::make_unique<Slot>(c, *this));
        }
    }

    volshadow::FrameInputs inputsFor(const ViewState& state, const scene::LightProjection& light,
                                     uint32_t width, uint32_t height) const {
        volshadow::FrameInputs in;
        const scene::Camera& cam = state.camera;
        in.camera = {toArray(glm::lookAt(cam.position, cam.position + cam.forward, cam.up)),
                     toArray(projectionOf(cam, double(width) / double(height))), float(cam.znear),
                     float(cam.zfar)};
        // The camera pass's surface distances: eye to surface along each pixel's ray, 0 where
        // the ray meets nothing.
        in.depth = {.kind = volshadow::DepthKind::EyeDistance,
                    .format = VK_FORMAT_R32_SFLOAT,
                    .width = width,
                    .height = height,
                    .layout = kHandedOver.layout};
        const scene::Light& l = state.light;
        in.light = {.type = l.type,
                    .position = toArray(l.position),
                    .direction = toArray(l.direction),
                    .up = toArray(l.up),
                    .intensity = toArray(l.intensity),
                    .innerConeAngle = float(l.innerConeAngle),
                    .outerConeAngle = float(l.outerConeAngle),
                    .projectorTexture = l.texture ? gpuScene.lightTexture() : VK_NULL_HANDLE};
        in.shadowMap.present = scene.hasGeometry();
        // volshadow's own shadow pass wrote it: distances, in volshadow's layout.
        in.shadowMap.kind = volshadow::ShadowMapKind::Distance;
        in.shadowMap.format = VK_FORMAT_R32_SFLOAT;
        in.shadowMap.size = state.shadowSize;
        for (uint32_t k = 0; k < light.faces; ++k) {
            in.shadowMap.viewProjection[k] = toArray(glm::dmat4(light.viewProjection[k]));
        }
        in.shadowMap.layout = kHandedOver.layout;
        in.shadowMap.contentVersion = shadowVersion;
        if (state.medium) {
            in.medium =
                volshadow::MediumInput{toArray(state.medium->sigmaS), toArray(state.medium->sigmaA),
                                       float(state.medium->g)};
        }
        if (!scene.bounds.empty) {
            in.sceneBounds =
                volshadow::BoundsInput{toArray(scene.bounds.min), toArray(scene.bounds.max)};
        }
        in.settings = state.settings;
        in.output = {.mode = volshadow::OutputMode::Images,
                     .format = VK_FORMAT_R32G32B32A32_SFLOAT,
                     .finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     .statusInScatterAlpha = true};
        return in;
    }

    /// Makes sure the shared shadow map exists with `desc`; a new one waits for the frames in
    /// flight that read the old one.
    void ensureShadowMap(const fg::ImageDesc& desc) {
        if (shadowMap && shadowMap->desc() == desc) {
            return;
        }
        if (shadowMap) {
            vkDeviceWaitIdle(context.device());
        }
        shadowMap = std::make_unique<vk::Image>(context, desc, kRendered);
        shadowState = fg::access::kNone;
    }

    void buildGraph(Slot& s, const ViewState& state, const scene::LightProjection& light,
                    bool drawShadow, const FrameTarget& target, const FrameExtras& extras) {
        const uint32_t w = target.image.desc.width;
        const uint32_t h = target.image.desc.height;
        s.graph = std::make_unique<fg::FrameGraph>();
        fg::FrameGraph& graph = *s.graph;

        fg::ImageHandle shadow;
        if (scene.hasGeometry()) {
            if (drawShadow) {
                const fg::ImageHandle into = graph.importImage("shadow map", shadowMap->physical(),
                                                               shadowState, kHandedOver);
                shadow =
                    passes::addShadowMapPasses(graph, s.resources, light, state.shadowSize, into);
            } else {
                shadow = graph.importImage("shadow map", shadowMap->physical(), kHandedOver,
                                           kHandedOver);
            }
        }
        const auto own = [&](const char* name, ImageSlot slot, VkFormat format) {
            const vk::Image& image =
                s.images.get(slot, {.width = w, .height = h, .format = format}, kRendered);
            return graph.importImage(name, image.physical(), fg::access::kNone, fg::access::kNone);
        };
        passes::CameraOutputs camera;
        camera.surfaceRadiance =
            own("surface radiance", kSurfaceRadiance, VK_FORMAT_R32G32B32A32_SFLOAT);
        camera.surfaceDistance = own("surface distance", kSurfaceDistance, VK_FORMAT_R32_SFLOAT);
        camera = passes::addCameraPass(graph, s.resources, w, h, shadow, camera);

        std::map<std::string, fg::ImageHandle> hostHandles{
            {"host-depth", camera.surfaceDistance},
            {"host-scatter", own("scatter", kScatter, VK_FORMAT_R32G32B32A32_SFLOAT)},
            {"host-transmittance",
             own("transmittance", kTransmittance, VK_FORMAT_R32G32B32A32_SFLOAT)}};
        if (shadow.valid()) {
            hostHandles["host-shadow-map"] = shadow;
        }
        addPlanPasses(graph, s.plan, hostHandles);

        s.target = graph.importImage("picture", target.image, target.initial, target.final);
        const DisplayInputs inputs{camera.surfaceRadiance, hostHandles.at("host-scatter"),
                                   hostHandles.at("host-transmittance")};
        fg::ImageHandle picture = addDisplayPass(graph, s.resources, "display", inputs, state.aov,
                                                 state.exposure, true, s.target);
        if (extras.overlay) {
            Slot* slot = &s;
            graph.addPass("overlay", fg::PassForm::Fragment,
                          [&](fg::PassBuilder& b) -> fg::ExecuteFn {
                              picture = b.write(picture, kOverlay);
                              const fg::ImageHandle drawn = picture;
                              return [slot, drawn](fg::PassContext& ctx) {
                                  slot->overlay(ctx.commandBuffer(), ctx.image(drawn));
                              };
                          });
        }
        if (extras.readBack) {
            const vk::Image& linearImage = s.images.get(
                kLinear, {.width = w, .height = h, .format = VK_FORMAT_R32G32B32A32_SFLOAT},
                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
            const fg::ImageHandle linearTarget = graph.importImage(
                "linear aov", linearImage.physical(), fg::access::kNone, fg::access::kNone);
            const fg::ImageHandle linearAov =
                addDisplayPass(graph, s.resources, "linear aov", inputs, state.aov, state.exposure,
                               false, linearTarget);
            const VkDeviceSize pixels = VkDeviceSize(w) * h;
            s.displayBytes =
                std::make_unique<vk::Buffer>(context, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
            s.linearBytes = std::make_unique<vk::Buffer>(context, pixels * 16,
                                                         VK_BUFFER_USAGE_TRANSFER_DST_BIT);
            Slot* slot = &s;
            // A copy, not a draw: compute form, which the DX9 fragment rules do not cover.
            graph.addPass("read back", fg::PassForm::Compute,
                          [&](fg::PassBuilder& b) -> fg::ExecuteFn {
                              b.read(picture, fg::access::kTransferSrc);
                              b.read(linearAov, fg::access::kTransferSrc);
                              b.sideEffect();
                              const fg::ImageHandle shown = picture;
                              const fg::ImageHandle values = linearAov;
                              return [slot, shown, values](fg::PassContext& ctx) {
                                  copyBack(ctx.commandBuffer(), ctx.image(shown),
                                           slot->displayBytes->handle());
                                  copyBack(ctx.commandBuffer(), ctx.image(values),
                                           slot->linearBytes->handle());
                              };
                          });
        }
        graph.compile();
    }

    vk::Context& context;
    const scene::Scene& scene;
    passes::GpuScene gpuScene;
    vk::PipelineLibrary pipelines;
    vk::Sampler nearest;
    vk::Sampler linear;
    vk::RequiredFeatureChain features;
    std::unique_ptr<volshadow::Volumetrics> volumetrics;
    std::vector<std::unique_ptr<Slot>> slots;

    std::unique_ptr<vk::Image> shadowMap;  ///< shared by the slots: drawn when the light moves
    fg::Access shadowState = fg::access::kNone;
    std::optional<ViewState> shadowFor;  ///< the state the shadow map was drawn for
    uint64_t shadowVersion = 0;          ///< ShadowMapInput::contentVersion
    std::optional<ViewState> previous;
};

HostRenderer::HostRenderer(vk::Context& context, const scene::Scene& scene, uint32_t framesInFlight)
    : impl_(std::make_unique<Impl>(context, scene, framesInFlight)) {}

HostRenderer::~HostRenderer() {
    vkDeviceWaitIdle(impl_->context.device());
}

FrameReport HostRenderer::record(VkCommandBuffer cmd, uint32_t slotIndex, const ViewState& state,
                                 const FrameTarget& target, const FrameExtras& extras) {
    Impl& impl = *impl_;
    if (slotIndex >= impl.slots.size()) {
        fail("viewer: frame slot {} of {}", slotIndex, impl.slots.size());
    }
    Impl::Slot& s = *impl.slots[slotIndex];
    const uint32_t w = target.image.desc.width;
    const uint32_t h = target.image.desc.height;
    FrameReport report;
    report.changes = impl.previous ? changesBetween(*impl.previous, state)
                                   : Changes{true, true, true, true, true};
    impl.previous = state;

    s.volume.source = impl.scene.source;
    s.volume.bounds = impl.scene.bounds;
    s.volume.camera = state.camera;
    s.volume.light = state.light;
    s.volume.medium = state.medium;
    const scene::LightProjection light = scene::makeLightProjection(s.volume);

    bool drawShadow = false;
    if (impl.scene.hasGeometry()) {
        drawShadow = !impl.shadowFor || !impl.shadowMap ||
                     changesBetween(*impl.shadowFor, state).lightPlacement ||
                     impl.shadowFor->shadowSize != state.shadowSize;
        if (drawShadow) {
            impl.ensureShadowMap(passes::shadowMapDesc(light, state.shadowSize));
            impl.shadowFor = state;
            ++impl.shadowVersion;
        }
    }
    const passes::FrameUniforms uniforms = passes::makeFrameUniforms(
        s.volume, light, w, h, state.shadowSize, state.settings.raymarch.steps);
    std::memcpy(s.frameUniforms.mapped(), &uniforms, sizeof(uniforms));

    const Clock::time_point updateStart = Clock::now();
    impl.volumetrics->update(slotIndex, impl.inputsFor(state, light, w, h));
    report.updateMs = msSince(updateStart);
    const volshadow::FrameReport done = impl.volumetrics->report(slotIndex);
    report.shadowResampled = done.shadowMapResampled;
    report.tablesRecomputed = done.tablesRecomputed;
    report.tablesUploaded = done.tablesUploaded;
    report.svdTerms = done.svdTerms;
    report.svdResidual = done.svdResidual;

    const Clock::time_point graphStart = Clock::now();
    s.plan.plan = impl.volumetrics->plan(slotIndex);
    const auto ownImage = [&](ImageSlot slot, VkFormat format) {
        return s.images.get(slot, {.width = w, .height = h, .format = format}, kRendered)
            .physical();
    };
    std::map<std::string, fg::PhysicalImage> hostImages{
        {"host-depth", ownImage(kSurfaceDistance, VK_FORMAT_R32_SFLOAT)},
        {"host-scatter", ownImage(kScatter, VK_FORMAT_R32G32B32A32_SFLOAT)},
        {"host-transmittance", ownImage(kTransmittance, VK_FORMAT_R32G32B32A32_SFLOAT)}};
    if (impl.shadowMap) {
        hostImages["host-shadow-map"] = impl.shadowMap->physical();
    }
    bindPlan(s.plan, hostImages);

    // Everything a compiled graph bakes in: rebuild only when one of these changed.
    const std::string shape = fmt::format(
        "{}x{} {} {}->{} shadow:{}:{}:{} light:{}:{} aov:{} exposure:{} overlay:{} read:{} "
        "plan:{}",
        w, h, int(target.image.desc.format), int(target.initial.layout), int(target.final.layout),
        drawShadow ? impl.shadowVersion : 0,
        reinterpret_cast<uintptr_t>(impl.shadowMap ? impl.shadowMap->handle() : VK_NULL_HANDLE),
        state.shadowSize, int(state.light.type), state.light.texture.has_value(), int(state.aov),
        state.exposure, bool(extras.overlay), extras.readBack, planShape(s.plan.plan));
    if (!s.graph || shape != s.shape) {
        impl.buildGraph(s, state, light, drawShadow, target, extras);
        s.shape = shape;
        report.graphRebuilt = true;
    }
    s.graph->rebindImport(s.target, target.image);
    rebindPersistent(*s.graph, s.plan);
    s.overlay = extras.overlay;
    s.readBack = extras.readBack;
    s.readWidth = w;
    s.readHeight = h;
    s.readBgra = bgra(target.image.desc.format);
    if (drawShadow) {
        impl.shadowState = kHandedOver;
    }

    s.timer.reset(cmd);
    fg::VulkanBackend backend(cmd, s.transients, &s.timer);
    s.graph->execute(backend);
    report.graphMs = msSince(graphStart);
    report.passes = s.graph->orderedPasses();
    report.shadowRendered = drawShadow;
    return report;
}

std::vector<vk::PassTime> HostRenderer::passTimes(uint32_t slot) const {
    return impl_->slots.at(slot)->timer.results();
}

FramePixels HostRenderer::pixels(uint32_t slotIndex) const {
    const Impl::Slot& s = *impl_->slots.at(slotIndex);
    FramePixels out;
    if (!s.readBack || !s.displayBytes) {
        return out;
    }
    out.width = s.readWidth;
    out.height = s.readHeight;
    const size_t count = size_t(out.width) * out.height;
    const auto* codes = reinterpret_cast<const uint8_t*>(s.displayBytes->mapped());
    out.rgb.resize(count * 3);
    for (size_t p = 0; p < count; ++p) {
        for (size_t c = 0; c < 3; ++c) {
            const size_t from = s.readBgra ? 2 - c : c;
            out.rgb[p * 3 + c] = codes[p * 4 + from];
        }
    }
    const auto* values = reinterpret_cast<const float*>(s.linearBytes->mapped());
    out.linear = FloatImage::make(out.width, out.height, {"R", "G", "B"});
    for (size_t p = 0; p < count; ++p) {
        for (size_t c = 0; c < 3; ++c) {
            out.linear.data[p * 3 + c] = values[p * 4 + c];
        }
    }
    return out;
}

}  // namespace vs::viewer
