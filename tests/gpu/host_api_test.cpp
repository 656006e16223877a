// The host-facing library (include/volshadow) on a device it did not create: every depth and
// shadow-map convention a host may hand in gives the pixels of volshadow's own renderer on the
// same scene; both ways in (the pass descriptions a host graph schedules, and record()) give
// the same pixels; missing device extensions and features, and bad fields, are refused by
// name; the host's allocation callbacks are used for everything volshadow creates.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <optional>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>

#include "fg/vulkan_backend.hpp"
#include "gpu/gpu_fixture.hpp"
#include "host_stand_in/host_raster.hpp"
#include "image/compare.hpp"
#include "passes/camera/camera_pass.hpp"
#include "passes/frame_uniforms.hpp"
#include "passes/gpu_scene.hpp"
#include "passes/shadow_map/shadow_map_pass.hpp"
#include "render/renderer.hpp"
#include "scene/light_projection.hpp"
#include "support/measured_bound.hpp"
#include "support/shipped_scenes.hpp"
#include "vk/device_requirements.hpp"
#include "vk/pipeline_library.hpp"
#include "volshadow/volshadow.hpp"

namespace vs::test {
namespace {

using host_stand_in::hostDepthReadable;
using host_stand_in::rasterDepth;
using volshadow::DepthConvention;
using volshadow::DepthKind;

constexpr uint32_t kWidth = 64;
constexpr uint32_t kHeight = 48;
constexpr uint32_t kShadowSize = 256;
constexpr uint32_t kSteps = 64;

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

/// The host in these tests: the shared validated context, handed over as if a host made it.
struct HostDeviceState {
    vk::RequiredFeatureChain features;  // what vk::Context enables, as a host would chain it
    volshadow::HostDevice device;
};

std::unique_ptr<HostDeviceState> hostDeviceOf(vk::Context& context) {
    auto state = std::make_unique<HostDeviceState>();
    state->device = {.instance = context.instance(),
                     .physicalDevice = context.physicalDevice(),
                     .device = context.device(),
                     .queue = context.queue(),
                     .queueFamily = context.queueFamily(),
                     .allocator = nullptr,
                     .enabledExtensions = vk::requiredDeviceExtensions(),
                     .enabledFeatures = &state->features.features};
    return state;
}

/// A convention a host may render its depth buffer and shadow map in.
struct Convention {
    const char* name;
    DepthKind kind = DepthKind::HardwareDepth;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    DepthConvention depth = DepthConvention::Standard;
    bool infiniteFar = false;  ///< reversed only: the far plane at infinity
    bool glStyle = false;      ///< a projection with [1][1] > 0: rows bottom to top
    VkFormat shadowFormat = VK_FORMAT_D32_SFLOAT;
    DepthConvention shadow = DepthConvention::Standard;
};

glm::dmat4 viewOf(const scene::Camera& camera) {
    return glm::lookAt(camera.position, camera.position + camera.forward, camera.up);
}

// A perspective in Vulkan clip space (y down) with depth in [0, 1] in the convention asked.
glm::dmat4 projectionOf(const scene::Camera& camera, double aspect, const Convention& c) {
    const double t = std::tan(camera.yfov / 2.0);
    const double n = camera.znear;
    const double f = camera.zfar;
    glm::dmat4 p(0.0);
    p[0][0] = 1.0 / (aspect * t);
    p[1][1] = (c.glStyle ? 1.0 : -1.0) / t;
    p[2][3] = -1.0;
    if (c.depth == DepthConvention::Standard) {
        p[2][2] = f / (n - f);
        p[3][2] = n * f / (n - f);
    } else if (c.infiniteFar) {
        p[2][2] = 0.0;
        p[3][2] = n;
    } else {
        p[2][2] = n / (f - n);
        p[3][2] = n * f / (f - n);
    }
    return p;
}

// The light's matrices as volshadow lays its own map out, in the shadow convention asked:
// a host that renders its map like this gets an exact copy. A perspective map's near plane
// moves out to a hundredth of its range, as a host would place it: volshadow's own map
// stores distances, and at its near/far of 1e-5 a standard-Z D32 map keeps only about
// 1e5 * 6e-8 = 0.6% of a distance (the spot's scatter then differs by 1.4% in rel. L1).
std::vector<glm::mat4> shadowMatrices(const scene::LightProjection& projection,
                                      DepthConvention convention) {
    std::vector<glm::mat4> out;
    for (uint32_t face = 0; face < projection.faces; ++face) {
        glm::dmat4 m(projection.viewProjection[face]);
        if (projection.type != scene::LightType::Directional) {
            const double f = projection.depthRange;
            const double n = 0.01 * f;
            for (int col = 0; col < 4; ++col) {
                m[col][2] = f / (f - n) * m[col][3];
            }
            m[3][2] -= f * n / (f - n);
        }
        if (convention == DepthConvention::Reversed) {
            // depth' = 1 - depth: z' = w - z.
            glm::dmat4 flip(1.0);
            flip[2][2] = -1.0;
            flip[3][2] = 1.0;
            m = flip * m;
        }
        out.emplace_back(m);
    }
    return out;
}

struct HostFrame {
    FloatImage scatter;
    FloatImage transmittance;
    FloatImage color;  ///< HostOptions::compositeOver
    std::vector<std::string> passes;
    std::vector<float> scatterAlpha;  ///< the scatter image's alpha, per pixel
    /// Per frame of HostOptions::frames: FrameReport::shadowMapResampled and the passes.
    std::vector<bool> resampled;
    std::vector<std::vector<std::string>> framePasses;
    std::vector<FloatImage> frameScatter;
    std::vector<volshadow::FrameReport> frameReports;
    /// HostOptions::otherSlot: the scatter of slot 0's frame, recorded with slot 1's.
    FloatImage otherScatter;
};

enum class Way { Record, Plan };

/// How a test's host hands its frame over.
struct HostOptions {
    Way way = Way::Record;
    /// Changes the inputs before update(): the error tests break one field.
    std::function<void(volshadow::FrameInputs&)> tweak;
    const VkAllocationCallbacks* allocator = nullptr;
    /// Composite into an RGBA16F colour target filled with this radiance (HostFrame::color)
    /// instead of writing the two images.
    std::optional<glm::vec3> compositeOver;
    /// Hand in volshadow's own shadow pass's map (R32F distances, its matrices) as
    /// ShadowMapKind::Distance instead of the convention's depth map.
    bool distanceShadow = false;
    /// Frames to run on the same frame slot (HostFrame::resampled, framePasses, frameScatter);
    /// `perFrame` changes the inputs of frame k before its update().
    uint32_t frames = 1;
    std::function<void(volshadow::FrameInputs&, uint32_t frame)> perFrame;
    /// The frame slot of frame k (default: slot 1 for every frame).
    std::function<uint32_t(uint32_t frame)> slotOf;
    /// Frames in flight: slot 0 gets these inputs (changed from the others by this function)
    /// and is updated after slot 1, and both frames are recorded into one command buffer
    /// (HostFrame::otherScatter), as frames in flight share a queue.
    std::function<void(volshadow::FrameInputs&)> otherSlot;
    /// A point light's host map with its six layers turned by this many degrees about the
    /// light (about the axis (1, 2, 3)): faces of the host's own orientation.
    double turnLayersDegrees = 0.0;
};

/// volshadow's own shadow pass into an R32F map of distances (its layout, `projection`),
/// left readable by fragment and compute shaders.
std::unique_ptr<vk::Image> distanceShadowMap(vk::Context& context, const passes::GpuScene& gpu,
                                             const scene::LightProjection& projection) {
    auto image = std::make_unique<vk::Image>(
        context, passes::shadowMapDesc(projection, kShadowSize),
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    vk::PipelineLibrary pipelines(context);
    vk::Buffer uniforms(context, sizeof(passes::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    const passes::PassResources resources{.pipelines = pipelines,
                                          .nearest = VK_NULL_HANDLE,
                                          .linear = VK_NULL_HANDLE,
                                          .frameUniforms = uniforms.handle(),
                                          .frameUniformBytes = sizeof(passes::FrameUniforms),
                                          .scene = gpu.scene(),
                                          .shadowed = true,
                                          .geometry = &gpu};
    fg::FrameGraph graph;
    const fg::ImageHandle target =
        graph.importImage("shadow map", image->physical(), vk::access::kNone, hostDepthReadable());
    (void)passes::addShadowMapPasses(graph, resources, projection, kShadowSize, target);
    graph.compile();
    fg::TransientPool pool(context);
    (void)fg::runGraph(context, graph, pool);
    return image;
}

/// A host graph in a few lines: allocates the intermediates, places a barrier before each
/// use the plan lists, and records the passes in order.
void recordPlan(vk::Context& context, VkCommandBuffer cmd, const volshadow::FramePlan& plan,
                const std::map<std::string, volshadow::ImageBinding>& hostImages,
                std::vector<std::unique_ptr<vk::Image>>& intermediates) {
    std::vector<volshadow::ImageBinding> bindings(plan.resources.size());
    std::vector<volshadow::ImageState> state(plan.resources.size());
    for (size_t i = 0; i < plan.resources.size(); ++i) {
        const volshadow::ResourceDescription& r = plan.resources[i];
        state[i] = r.initial;
        if (r.role == volshadow::ResourceRole::Intermediate) {
            intermediates.push_back(
                std::make_unique<vk::Image>(context,
                                            vk::ImageDesc{.width = r.width,
                                                          .height = r.height,
                                                          .format = r.format,
                                                          .mipLevels = r.mipLevels,
                                                          .layers = r.layers,
                                                          .cube = r.cube},
                                            r.usage));
            const vk::PhysicalImage made = intermediates.back()->physical();
            bindings[i] = {made.image, made.view, made.subresourceViews};
            state[i] = {};
        } else if (r.role != volshadow::ResourceRole::Persistent) {
            bindings[i] = hostImages.at(r.name);
        } else {
            bindings[i] = {r.image, VK_NULL_HANDLE};
        }
    }
    const auto transition = [&](size_t i, const volshadow::ImageState& to, bool write) {
        volshadow::ImageState& from = state[i];
        const bool wrote = (from.access & vk::kWriteAccessMask) != 0;
        if (from.layout == to.layout && !wrote && !write) {
            from.stage |= to.stage;
            from.access |= to.access;
            return;
        }
        VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
        b.srcStageMask = from.stage;
        b.srcAccessMask = from.access & vk::kWriteAccessMask;
        b.dstStageMask = to.stage;
        b.dstAccessMask = to.access;
        b.oldLayout = from.layout;
        b.newLayout = to.layout;
        b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.image = bindings[i].image;
        b.subresourceRange = {vk::aspectOf(plan.resources[i].format), 0, VK_REMAINING_MIP_LEVELS, 0,
                              VK_REMAINING_ARRAY_LAYERS};
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.imageMemoryBarrierCount = 1;
        dependency.pImageMemoryBarriers = &b;
        vkCmdPipelineBarrier2(cmd, &dependency);
        from = to;
    };
    for (const volshadow::PassDescription& pass : plan.passes) {
        for (const volshadow::ResourceUse& use : pass.uses) {
            transition(use.resource, {use.stage, use.access, use.layout}, use.write);
        }
        pass.record(cmd, bindings);
    }
    for (size_t i = 0; i < plan.resources.size(); ++i) {
        if (plan.resources[i].role != volshadow::ResourceRole::Intermediate) {
            transition(i, plan.resources[i].final, false);
        }
    }
}

HostFrame renderThroughHost(vk::Context& context, const scene::Scene& s, const Convention& c,
                            const volshadow::Settings& settings, const HostOptions& options = {}) {
    const passes::GpuScene gpu(context, s);
    const scene::LightProjection lightProjection = scene::makeLightProjection(s);
    const double aspect = double(kWidth) / double(kHeight);
    const glm::dmat4 view = viewOf(s.camera);
    const glm::dmat4 projection = projectionOf(s.camera, aspect, c);
    const bool reversed = c.depth == DepthConvention::Reversed;

    // The host's depth input.
    std::unique_ptr<vk::Image> depth;
    if (c.kind == DepthKind::HardwareDepth) {
        const glm::mat4 viewProjection(projection * view);
        depth = rasterDepth(context, gpu, {&viewProjection, 1}, kWidth, kHeight, c.depthFormat,
                            reversed);
    } else {
        // A linear input, as a host's G-buffer would hold it: the D32 buffer's depths
        // unprojected on the CPU to eye distances or view depths, 0 where nothing was drawn.
        const glm::mat4 viewProjection(projection * view);
        const std::unique_ptr<vk::Image> hardware = rasterDepth(
            context, gpu, {&viewProjection, 1}, kWidth, kHeight, VK_FORMAT_D32_SFLOAT, reversed);
        const std::vector<float> d = vk::readbackFloats(context, *hardware, hostDepthReadable());
        const glm::dmat4 inverse = glm::inverse(projection);
        std::vector<float> linear(d.size(), 0.0f);
        for (uint32_t y = 0; y < kHeight; ++y) {
            for (uint32_t x = 0; x < kWidth; ++x) {
                const size_t i = size_t(y) * kWidth + x;
                if (d[i] == (reversed ? 0.0f : 1.0f)) {
                    continue;
                }
                const glm::dvec4 q =
                    inverse * glm::dvec4(2.0 * (x + 0.5) / kWidth - 1.0,
                                         2.0 * (y + 0.5) / kHeight - 1.0, d[i], 1.0);
                const glm::dvec3 p = glm::dvec3(q) / q.w;
                linear[i] = float(c.kind == DepthKind::EyeDistance ? glm::length(p) : -p.z);
            }
        }
        depth = std::make_unique<vk::Image>(
            context, vk::ImageDesc{.width = kWidth, .height = kHeight, .format = c.depthFormat},
            VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
        vk::uploadImage(context, *depth, std::as_bytes(std::span(linear)), hostDepthReadable());
    }
    std::vector<glm::mat4> shadowVps = shadowMatrices(lightProjection, c.shadow);
    if (options.turnLayersDegrees != 0.0 && lightProjection.faces == 6) {
        const glm::dvec3 l = s.light.position;
        const glm::dmat4 turn =
            glm::translate(glm::dmat4(1.0), l) *
            glm::rotate(glm::dmat4(1.0), glm::radians(options.turnLayersDegrees),
                        glm::normalize(glm::dvec3(1, 2, 3))) *
            glm::translate(glm::dmat4(1.0), -l);
        for (glm::mat4& vp : shadowVps) {
            vp = glm::mat4(glm::dmat4(vp) * turn);
        }
    }
    std::unique_ptr<vk::Image> shadow;
    if (s.hasGeometry() && options.distanceShadow) {
        shadow = distanceShadowMap(context, gpu, lightProjection);
        shadowVps.assign(lightProjection.viewProjection.begin(),
                         lightProjection.viewProjection.begin() + lightProjection.faces);
    } else if (s.hasGeometry()) {
        shadow = rasterDepth(context, gpu, shadowVps, kShadowSize, kShadowSize, c.shadowFormat,
                             c.shadow == DepthConvention::Reversed);
    }

    const std::unique_ptr<HostDeviceState> host = hostDeviceOf(context);
    host->device.allocator = options.allocator;
    const std::unique_ptr<volshadow::Volumetrics> volumetrics =
        volshadow::Volumetrics::create({.device = host->device, .framesInFlight = 2});
    volshadow::FrameInputs in;
    in.camera = {toArray(view), toArray(projection), float(s.camera.znear), float(s.camera.zfar)};
    in.depth = {.kind = c.kind,
                .convention = c.depth,
                .format = c.depthFormat,
                .width = kWidth,
                .height = kHeight,
                .layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const scene::Light& l = s.light;
    in.light = {.type = l.type,
                .position = toArray(l.position),
                .direction = toArray(l.direction),
                .up = toArray(l.up),
                .intensity = toArray(l.intensity),
                .innerConeAngle = float(l.innerConeAngle),
                .outerConeAngle = float(l.outerConeAngle)};
    in.shadowMap.present = shadow != nullptr;
    in.shadowMap.format = options.distanceShadow ? VK_FORMAT_R32_SFLOAT : c.shadowFormat;
    if (options.distanceShadow) {
        in.shadowMap.kind = volshadow::ShadowMapKind::Distance;
    }
    in.shadowMap.size = kShadowSize;
    in.shadowMap.convention = c.shadow;
    for (size_t k = 0; k < shadowVps.size(); ++k) {
        in.shadowMap.viewProjection[k] = toArray(glm::dmat4(shadowVps[k]));
    }
    if (s.medium) {
        in.medium = volshadow::MediumInput{toArray(s.medium->sigmaS), toArray(s.medium->sigmaA),
                                           float(s.medium->g)};
    }
    if (!s.bounds.empty) {  // as the own renderer knows them
        in.sceneBounds = volshadow::BoundsInput{toArray(s.bounds.min), toArray(s.bounds.max)};
    }
    in.settings = settings;
    in.output = {.mode = volshadow::OutputMode::Images,
                 .format = VK_FORMAT_R32G32B32A32_SFLOAT,
                 .finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    if (options.compositeOver) {
        in.output = {.mode = volshadow::OutputMode::CompositeIntoColor,
                     .format = VK_FORMAT_R16G16B16A16_SFLOAT};
    }
    if (options.tweak) {
        options.tweak(in);
    }
    const vk::ImageDesc outputDesc{.width = kWidth, .height = kHeight};
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    vk::Image scatter(context, outputDesc, usage);
    vk::Image transmittance(context, outputDesc, usage);
    vk::Image otherScatter(context, outputDesc, usage);
    vk::Image otherTransmittance(context, outputDesc, usage);
    vk::Image color(context,
                    {.width = kWidth, .height = kHeight, .format = VK_FORMAT_R16G16B16A16_SFLOAT},
                    usage | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    if (options.compositeOver) {
        const glm::vec3 over = *options.compositeOver;
        std::vector<uint16_t> texels;
        for (size_t i = 0; i < size_t(kWidth) * kHeight; ++i) {
            for (float v : {over.x, over.y, over.z, 1.0f}) {
                texels.push_back(uint16_t(glm::packHalf1x16(v)));
            }
        }
        vk::uploadImage(context, color, std::as_bytes(std::span(texels)),
                        vk::access::kColorAttachment);
    }
    const volshadow::FrameImages images{
        .depth = {depth->handle(), depth->view()},
        .shadowMap = shadow ? volshadow::ImageBinding{shadow->handle(), shadow->view(),
                                                      shadow->physical().subresourceViews}
                            : volshadow::ImageBinding{},
        .scatter = {scatter.handle(), scatter.view()},
        .transmittance = {transmittance.handle(), transmittance.view()},
        .color = {color.handle(), color.view()}};
    const vk::Access written{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE,
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, "host-output"};
    const auto rgb = [](const std::vector<float>& rgba) {
        FloatImage image = FloatImage::make(kWidth, kHeight, {"R", "G", "B"});
        for (size_t i = 0; i < size_t(kWidth) * kHeight; ++i) {
            for (size_t ch = 0; ch < 3; ++ch) {
                image.data[i * 3 + ch] = rgba[i * 4 + ch];
            }
        }
        return image;
    };
    HostFrame out;
    std::vector<std::unique_ptr<vk::Image>> intermediates;
    const auto recordSlot = [&](VkCommandBuffer cmd, uint32_t slot,
                                const volshadow::FrameImages& frameImages) {
        if (options.way == Way::Record) {
            volumetrics->record(cmd, slot, frameImages);
            return;
        }
        recordPlan(context, cmd, volumetrics->plan(slot),
                   {{"host-depth", frameImages.depth},
                    {"host-shadow-map", frameImages.shadowMap},
                    {"host-scatter", frameImages.scatter},
                    {"host-transmittance", frameImages.transmittance},
                    {"host-color", frameImages.color}},
                   intermediates);
    };
    volshadow::FrameImages otherImages = images;
    otherImages.scatter = {otherScatter.handle(), otherScatter.view()};
    otherImages.transmittance = {otherTransmittance.handle(), otherTransmittance.view()};
    uint32_t slot = 1;
    for (uint32_t frame = 0; frame < std::max(options.frames, 1u); ++frame) {
        if (options.perFrame) {
            options.perFrame(in, frame);
        }
        slot = options.slotOf ? options.slotOf(frame) : 1;
        volumetrics->update(slot, in);
        if (options.otherSlot) {
            volshadow::FrameInputs other = in;
            options.otherSlot(other);
            volumetrics->update(0, other);
        }
        context.submitAndWait([&](VkCommandBuffer cmd) {
            recordSlot(cmd, slot, images);
            if (options.otherSlot) {
                recordSlot(cmd, 0, otherImages);
            }
        });
        out.resampled.push_back(volumetrics->report(slot).shadowMapResampled);
        out.framePasses.push_back(volumetrics->report(slot).passes);
        out.frameReports.push_back(volumetrics->report(slot));
        if (!options.compositeOver) {
            out.frameScatter.push_back(rgb(vk::readbackFloats(context, scatter, written)));
        }
    }
    if (options.otherSlot) {
        out.otherScatter = rgb(vk::readbackFloats(context, otherScatter, written));
    }
    if (options.compositeOver) {
        const std::vector<std::byte> bytes =
            vk::readbackImage(context, color, vk::access::kColorAttachment);
        std::vector<float> rgba(bytes.size() / 2);
        for (size_t i = 0; i < rgba.size(); ++i) {
            uint16_t half = 0;
            std::memcpy(&half, bytes.data() + 2 * i, 2);
            rgba[i] = glm::unpackHalf1x16(half);
        }
        out.color = rgb(rgba);
    } else {
        const std::vector<float> rgba = vk::readbackFloats(context, scatter, written);
        out.scatter = rgb(rgba);
        for (size_t i = 3; i < rgba.size(); i += 4) {
            out.scatterAlpha.push_back(rgba[i]);
        }
        out.transmittance = rgb(vk::readbackFloats(context, transmittance, written));
    }
    out.passes = volumetrics->report(slot).passes;
    return out;
}

render::RenderSettings ownSettings(render::Aov aov) {
    render::RenderSettings r;
    r.width = kWidth;
    r.height = kHeight;
    r.method = render::Method::Raymarch;
    r.steps = kSteps;
    r.shadowSize = kShadowSize;
    r.aov = aov;
    return r;
}

volshadow::Settings raymarchSettings() {
    volshadow::Settings s;
    s.method = volshadow::Method::Raymarch;
    s.raymarch.steps = kSteps;
    return s;
}

/// Min-max with the ray march's step count: the epipole march near the light uses it, as the
/// own renderer's does.
volshadow::Settings minmaxSettings() {
    volshadow::Settings s = raymarchSettings();
    s.method = volshadow::Method::Minmax;
    return s;
}

class HostApi : public GpuTest {};

// A distance map in volshadow's layout with eye-distance depth against volshadow's renderer:
// 2.9e-5 rel. L1 measured (canopy), 3x headroom.
constexpr double kDistanceMapBound = 9e-5;

TEST_F(HostApi, StandardD32MatchesTheOwnRendererOnEveryLight) {
    for (const char* name : {"colonnade.gltf", "window_room.gltf", "canopy.gltf"}) {
        const scene::Scene s = shipped(name);
        render::Renderer renderer(context(), s);
        const FloatImage own = renderer.render(ownSettings(render::Aov::Scatter)).image;
        const FloatImage ownT = renderer.render(ownSettings(render::Aov::Transmittance)).image;
        const HostFrame host = renderThroughHost(context(), s, {"d32"}, raymarchSettings());
        EXPECT_EQ(countNonFinite(host.scatter), 0u);
        const ImageDiff diff = compareImages(host.scatter, own);
        const ImageDiff diffT = compareImages(host.transmittance, ownT);
        std::cout << name << ": host vs own scatter rel L1 " << diff.relativeL1 << " max "
                  << diff.maxAbs << ", transmittance rel L1 " << diffT.relativeL1 << "\n";
        EXPECT_LT(diff.relativeL1, 1.5e-4) << name;   // 4.4e-5 measured (window_room), 3x
        EXPECT_LT(diffT.relativeL1, 1.5e-5) << name;  // 3.8e-6 measured (canopy), 4x
    }
}

/// The rows of a host image rendered with a GL-style projection, in Vulkan's order.
FloatImage flippedRows(const FloatImage& image) {
    FloatImage out = image;
    const size_t row = size_t(image.width) * image.channels.size();
    for (uint32_t y = 0; y < image.height; ++y) {
        std::copy_n(image.data.begin() + std::ptrdiff_t(y * row), row,
                    out.data.begin() + std::ptrdiff_t((image.height - 1 - y) * row));
    }
    return out;
}

struct ConventionCase {
    Convention convention;
    double scatterBound;  ///< rel. L1 against standard D32; each from its measured error
};

TEST_F(HostApi, EveryDepthConventionGivesTheSamePixels) {
    using DC = DepthConvention;
    // Bounds from the measured rel. L1 against standard D32 (printed below). Float formats
    // differ by rounding and by edge pixels (a GL-style matrix flips the raster's top-left
    // rule; canopy's 8.3e-5 is the worst): 2.5e-4, 3x headroom. D16 camera depth keeps
    // 1/65536 of the depth range (0.17% to 0.24% measured): 5e-3, 2x headroom. The shadow
    // conventions change stored distances far below the comparison's bias (0 measured).
    constexpr double kFloat = 2.5e-4;
    constexpr double kD16 = 5e-3;
    const std::vector<ConventionCase> cases{
        {{"d32-reversed", DepthKind::HardwareDepth, VK_FORMAT_D32_SFLOAT, DC::Reversed}, kFloat},
        {{"d32-reversed-infinite", DepthKind::HardwareDepth, VK_FORMAT_D32_SFLOAT, DC::Reversed,
          true},
         kFloat},
        {{"d32s8", DepthKind::HardwareDepth, VK_FORMAT_D32_SFLOAT_S8_UINT}, kFloat},
        {{"x8d24", DepthKind::HardwareDepth, VK_FORMAT_X8_D24_UNORM_PACK32}, kFloat},
        {{"d24s8-reversed", DepthKind::HardwareDepth, VK_FORMAT_D24_UNORM_S8_UINT, DC::Reversed},
         kFloat},
        {{"d16", DepthKind::HardwareDepth, VK_FORMAT_D16_UNORM}, kD16},
        {{"d16-reversed", DepthKind::HardwareDepth, VK_FORMAT_D16_UNORM, DC::Reversed}, kD16},
        {{"gl-style", DepthKind::HardwareDepth, VK_FORMAT_D32_SFLOAT, DC::Standard, false, true},
         kFloat},
        {{"eye-distance-r32f", DepthKind::EyeDistance, VK_FORMAT_R32_SFLOAT}, kFloat},
        {{"view-depth-r32f", DepthKind::ViewDepth, VK_FORMAT_R32_SFLOAT}, kFloat},
        {{"shadow-reversed", DepthKind::HardwareDepth, VK_FORMAT_D32_SFLOAT, DC::Standard, false,
          false, VK_FORMAT_D32_SFLOAT, DC::Reversed},
         kFloat},
        {{"shadow-d16", DepthKind::HardwareDepth, VK_FORMAT_D32_SFLOAT, DC::Standard, false, false,
          VK_FORMAT_D16_UNORM},
         kD16},
    };
    for (const char* name : {"colonnade.gltf", "window_room.gltf", "canopy.gltf"}) {
        const scene::Scene s = shipped(name);
        const HostFrame base = renderThroughHost(context(), s, {"d32"}, raymarchSettings());
        for (const ConventionCase& k : cases) {
            HostFrame frame = renderThroughHost(context(), s, k.convention, raymarchSettings());
            if (k.convention.glStyle) {
                frame.scatter = flippedRows(frame.scatter);
                frame.transmittance = flippedRows(frame.transmittance);
            }
            EXPECT_EQ(countNonFinite(frame.scatter), 0u);
            EXPECT_EQ(countNonFinite(frame.transmittance), 0u);
            const ImageDiff diff = compareImages(frame.scatter, base.scatter);
            const ImageDiff diffT = compareImages(frame.transmittance, base.transmittance);
            std::cout << name << " " << k.convention.name << ": scatter rel L1 " << diff.relativeL1
                      << " max " << diff.maxAbs << ", transmittance rel L1 " << diffT.relativeL1
                      << "\n";
            EXPECT_LT(diff.relativeL1, k.scatterBound) << name << " " << k.convention.name;
            EXPECT_LT(diffT.relativeL1, k.scatterBound) << name << " " << k.convention.name;
        }
    }
}

TEST_F(HostApi, BothWaysInGiveTheSamePixelsAndThePlanDescribesEveryUse) {
    const volshadow::Settings minmax = minmaxSettings();
    for (const char* name : {"colonnade.gltf", "window_room.gltf", "canopy.gltf"}) {
        const scene::Scene s = shipped(name);
        for (const volshadow::Settings& settings : {raymarchSettings(), minmax}) {
            const HostFrame recorded = renderThroughHost(context(), s, {"d32"}, settings);
            const HostFrame planned =
                renderThroughHost(context(), s, {"d32"}, settings, {.way = Way::Plan});
            // The same pass functions on the same inputs: only the barriers differ.
            EXPECT_EQ(compareImages(planned.scatter, recorded.scatter).maxAbs, 0.0) << name;
            EXPECT_EQ(compareImages(planned.transmittance, recorded.transmittance).maxAbs, 0.0)
                << name;
            EXPECT_EQ(planned.passes, recorded.passes);
        }
    }
}

TEST_F(HostApi, MinmaxThroughTheHostMatchesTheOwnRenderer) {
    const volshadow::Settings minmax = minmaxSettings();
    for (const char* name : {"colonnade.gltf", "window_room.gltf", "canopy.gltf"}) {
        const scene::Scene s = shipped(name);
        render::Renderer renderer(context(), s);
        render::RenderSettings r = ownSettings(render::Aov::Scatter);
        r.method = render::Method::Minmax;
        const FloatImage own = renderer.render(r).image;
        const HostFrame host = renderThroughHost(context(), s, {"d32"}, minmax);
        EXPECT_EQ(countNonFinite(host.scatter), 0u);
        const ImageDiff diff = compareImages(host.scatter, own);
        std::cout << name << ": minmax host vs own scatter rel L1 " << diff.relativeL1 << " max "
                  << diff.maxAbs << " at " << diff.worstX << "," << diff.worstY << "\n";
        EXPECT_LT(diff.relativeL1, 1.5e-4) << name;  // as the ray march's bound above
    }
}

// A host picks each pass's form as --pass-form does (Settings::path, Settings::passForms): the
// compute forms run the same GLSL functions, so the frame matches the fragment one up to the
// prefix sums' order of addition (3.6e-7 relative L1 in tests/gpu/minmax_forms_test.cpp).
TEST_F(HostApi, AHostPicksEachPassFormAndTheComputeFrameMatchesTheFragmentOne) {
    const auto has = [](const HostFrame& f, const std::string& pass) {
        return std::find(f.passes.begin(), f.passes.end(), pass) != f.passes.end();
    };
    for (const char* name : {"colonnade.gltf", "window_room.gltf", "canopy.gltf"}) {
        const scene::Scene s = shipped(name);
        const volshadow::Settings fragmentSettings = minmaxSettings();
        volshadow::Settings computeSettings = fragmentSettings;
        computeSettings.path = volshadow::PassForm::Compute;
        volshadow::Settings mixedSettings = fragmentSettings;  // the tree's passes in compute
        mixedSettings.passForms["tree"] = volshadow::PassForm::Compute;
        const HostFrame fragment = renderThroughHost(context(), s, {"d32"}, fragmentSettings);
        const HostFrame compute = renderThroughHost(context(), s, {"d32"}, computeSettings);
        const HostFrame mixed = renderThroughHost(context(), s, {"d32"}, mixedSettings);
        // The forms the host asked for ran: the tree in one dispatch or a pass a level.
        EXPECT_TRUE(has(fragment, "minmax merge") && !has(fragment, "minmax tree")) << name;
        EXPECT_TRUE(has(compute, "minmax tree") && !has(compute, "minmax merge")) << name;
        EXPECT_TRUE(has(mixed, "minmax tree") && !has(mixed, "minmax merge")) << name;
        for (const HostFrame* other : {&compute, &mixed}) {
            EXPECT_EQ(countNonFinite(other->scatter), 0u) << name;
            const ImageDiff diff = compareImages(other->scatter, fragment.scatter);
            std::cout << name << (other == &compute ? ": compute" : ": tree in compute")
                      << " vs fragment host scatter rel L1 " << diff.relativeL1 << " max "
                      << diff.maxAbs << "\n";
            // Measured: 3.6e-7 (colonnade, compute: the prefix sums); 0 elsewhere and for the tree.
            EXPECT_LT(diff.relativeL1, boundFromMeasured(3.6e-7)) << name;
            EXPECT_EQ(compareImages(other->transmittance, fragment.transmittance).maxAbs, 0.0)
                << name;
        }
    }
}

TEST_F(HostApi, AShadowMapOfDistancesInVolshadowsLayoutAddsNoError) {
    for (const char* name : {"colonnade.gltf", "window_room.gltf", "canopy.gltf"}) {
        const scene::Scene s = shipped(name);
        render::Renderer renderer(context(), s);
        const FloatImage own = renderer.render(ownSettings(render::Aov::Scatter)).image;
        // The camera's depth as eye distances too: then nothing of the host path converts
        // depth, and only the camera rebuilt from float matrices differs from the renderer.
        const HostFrame host = renderThroughHost(
            context(), s, {"eye-distance-r32f", DepthKind::EyeDistance, VK_FORMAT_R32_SFLOAT},
            raymarchSettings(), {.distanceShadow = true});
        const HostFrame depth = renderThroughHost(
            context(), s, {"eye-distance-r32f", DepthKind::EyeDistance, VK_FORMAT_R32_SFLOAT},
            raymarchSettings());
        EXPECT_EQ(countNonFinite(host.scatter), 0u);
        const ImageDiff diff = compareImages(host.scatter, own);
        const ImageDiff viaDepth = compareImages(depth.scatter, own);
        std::cout << name << ": distance map vs own scatter rel L1 " << diff.relativeL1 << " max "
                  << diff.maxAbs << " (a D32 map: rel L1 " << viaDepth.relativeL1 << ")\n";
        // What is left is the camera path's (the same with a D32 map, 1.9e-5 and 2.9e-5 on
        // colonnade and canopy): the copy adds nothing, where the D32 map's depth-to-distance
        // step does (window_room: 4.3e-5 with it, 1.4e-5 without).
        EXPECT_LE(diff.relativeL1, viaDepth.relativeL1 * (1.0 + 1e-6)) << name;
        EXPECT_LT(diff.relativeL1, kDistanceMapBound) << name;
    }
}

// A point light's host map whose six layers are not volshadow's faces: each face is drawn
// only with the host layers that can supply it (18 to 26 draws of 36 for turned layers,
// host_shadow_coverage_test), and the pixels stay those of the aligned map but for the
// resampling of a differently oriented grid.
TEST_F(HostApi, APointLightsTurnedHostLayersGiveTheAlignedPixels) {
    const scene::Scene s = shipped("window_room.gltf");
    const HostFrame aligned = renderThroughHost(context(), s, {"d32"}, raymarchSettings());
    for (double degrees : {30.0, 45.0}) {
        SCOPED_TRACE(degrees);
        const HostFrame turned = renderThroughHost(context(), s, {"d32"}, raymarchSettings(),
                                                   {.turnLayersDegrees = degrees});
        const ImageDiff d = compareImages(turned.scatter, aligned.scatter);
        // Measured 1.9e-2 and 1.5e-2 rel. L1 (max 0.036, 0.040), the same with every layer
        // drawn for every face: shadow edges move by up to a texel of the 256 map between
        // the two grids. Bounds with 30% and 50% headroom; a face left without a layer it
        // needs sees no occluder there (light leaks: 3.5e-2 and 0.12 rel. L1 with each face
        // given only the host layer of its own index).
        EXPECT_LT(d.relativeL1, 2.5e-2);
        EXPECT_LT(d.maxAbs, 0.06);
        EXPECT_EQ(d.nonFiniteA, 0u);
    }
}

TEST_F(HostApi, AShadowMapOfTheSameVersionIsNotResampledAgain) {
    const scene::Scene s = shipped("colonnade.gltf");
    const uint64_t versions[] = {7, 7, 8, 0, 0};
    const HostFrame frames = renderThroughHost(
        context(), s, {"d32"}, raymarchSettings(),
        {.frames = 5, .perFrame = [&](volshadow::FrameInputs& in, uint32_t frame) {
             in.shadowMap.contentVersion = versions[frame];
         }});
    // 7 first, 7 kept, 8 a new map, 0 (unknown) resampled every frame.
    EXPECT_EQ(frames.resampled, (std::vector<bool>{true, false, true, true, true}));
    const auto hasShadowPass = [](const std::vector<std::string>& passes) {
        return std::any_of(passes.begin(), passes.end(),
                           [](const std::string& p) { return p.rfind("host shadow", 0) == 0; });
    };
    EXPECT_TRUE(hasShadowPass(frames.framePasses[0]));
    EXPECT_FALSE(hasShadowPass(frames.framePasses[1]));
    for (size_t k = 1; k < frames.frameScatter.size(); ++k) {
        // The kept copy is the copy: the same pixels.
        EXPECT_EQ(compareImages(frames.frameScatter[k], frames.frameScatter[0]).maxAbs, 0.0) << k;
    }
    // A moved light makes the copy stale whatever the version says.
    const HostFrame moved =
        renderThroughHost(context(), s, {"d32"}, raymarchSettings(),
                          {.frames = 2, .perFrame = [](volshadow::FrameInputs& in, uint32_t frame) {
                               in.shadowMap.contentVersion = 3;
                               in.light.position[0] += frame == 1 ? 0.25f : 0.0f;
                           }});
    EXPECT_EQ(moved.resampled, (std::vector<bool>{true, true}));
}

bool hasUploadPass(const std::vector<std::string>& passes) {
    return std::find(passes.begin(), passes.end(), "upload svd tables") != passes.end();
}

// The per-frame path keeps the SVD tables: computed once per distinct input (shared by the
// slots), copied into a slot's images by a transfer pass only when they hold other tables.
// Frames 0-3 and 6-7 have the scene's medium, frames 4-5 a denser one (other tables, not
// only another scale); the frames alternate between the two slots.
TEST_F(HostApi, TablesAreComputedOncePerInputAndUploadedOncePerSlot) {
    for (const char* name : {"window_room.gltf", "colonnade.gltf"}) {  // point: P; spot: Gamma
        for (const Way way : {Way::Record, Way::Plan}) {
            SCOPED_TRACE(fmt::format("{}, way {}", name, way == Way::Record ? "record" : "plan"));
            const scene::Scene s = shipped(name);
            const auto denser = [](volshadow::FrameInputs& in) {
                for (float& a : in.medium->sigmaA) {
                    a = a * 1.5f + 0.02f;
                }
            };
            const HostFrame frames =
                renderThroughHost(context(), s, {"d32"}, minmaxSettings(),
                                  {.way = way,
                                   .frames = 8,
                                   .perFrame =
                                       [&s, &denser](volshadow::FrameInputs& in, uint32_t frame) {
                                           in.shadowMap.contentVersion = 1;
                                           in.medium->sigmaA = toArray(s.medium->sigmaA);
                                           if (frame == 4 || frame == 5) {
                                               denser(in);
                                           }
                                       },
                                   .slotOf = [](uint32_t frame) { return frame % 2; }});
            std::vector<bool> computed, uploaded, uploadPass;
            for (size_t k = 0; k < frames.frameReports.size(); ++k) {
                computed.push_back(frames.frameReports[k].tablesRecomputed);
                uploaded.push_back(frames.frameReports[k].tablesUploaded);
                uploadPass.push_back(hasUploadPass(frames.framePasses[k]));
            }
            // Frame 6 is back at the first inputs: cached, but slot 0's images hold frame 4's.
            EXPECT_EQ(computed,
                      (std::vector<bool>{true, false, false, false, true, false, false, false}));
            EXPECT_EQ(uploaded,
                      (std::vector<bool>{true, true, false, false, true, true, true, true}));
            EXPECT_EQ(uploadPass, uploaded);
            // The same inputs give the same pixels, whichever slot and wherever the tables
            // came from; frames 4 and 5 are a fresh host's frame of the denser medium, so
            // each read the tables uploaded for it.
            for (size_t k : {1, 2, 3, 6, 7}) {
                EXPECT_EQ(compareImages(frames.frameScatter[k], frames.frameScatter[0]).maxAbs, 0.0)
                    << k;
            }
            const HostFrame fresh =
                renderThroughHost(context(), s, {"d32"}, minmaxSettings(), {.tweak = denser});
            for (size_t k : {4, 5}) {
                EXPECT_EQ(compareImages(frames.frameScatter[k], fresh.scatter).maxAbs, 0.0) << k;
            }
            EXPECT_GT(compareImages(frames.frameScatter[4], frames.frameScatter[0]).relativeL1,
                      0.05);
        }
    }
}

// Frames in flight: slot 0 is updated while slot 1's frame is not yet recorded, and both are
// recorded into one command buffer (with no barrier of the host's between them, as two frames
// on a queue). Each slot renders its own inputs: the same pixels as the slot alone. Slots
// sharing a uniform buffer or table images would give slot 1 slot 0's light, and
// synchronization validation would report the shared images' writes.
TEST_F(HostApi, TwoSlotsInOneSubmissionKeepTheirOwnFrames) {
    for (const char* name : {"window_room.gltf", "colonnade.gltf"}) {
        SCOPED_TRACE(name);
        const scene::Scene s = shipped(name);
        const auto brighter = [](volshadow::FrameInputs& in) {
            for (float& c : in.light.intensity) {
                c *= 3.0f;
            }
            in.camera.view[12] += 0.05f;  // and a camera a little to the side: other tables
        };
        const HostFrame both =
            renderThroughHost(context(), s, {"d32"}, minmaxSettings(), {.otherSlot = brighter});
        const HostFrame alone = renderThroughHost(context(), s, {"d32"}, minmaxSettings());
        const HostFrame otherAlone =
            renderThroughHost(context(), s, {"d32"}, minmaxSettings(), {.tweak = brighter});
        EXPECT_EQ(compareImages(both.scatter, alone.scatter).maxAbs, 0.0);
        EXPECT_EQ(compareImages(both.otherScatter, otherAlone.scatter).maxAbs, 0.0);
        EXPECT_GT(compareImages(both.otherScatter, both.scatter).relativeL1, 1.0);
    }
}

TEST_F(HostApi, TheScatterAlphaCarriesTheMinmaxStatusWhenAsked) {
    // The window room's light is in view (pixels near it are marched), and a low traversal
    // bound makes some traversals reach it.
    const scene::Scene s = shipped("window_room.gltf");
    constexpr uint32_t kIterations = 24;
    render::Renderer renderer(context(), s);
    render::RenderSettings r = ownSettings(render::Aov::Scatter);
    r.method = render::Method::Minmax;
    r.minmax.maxIterations = kIterations;
    const render::FrameResult own = renderer.render(r);
    volshadow::Settings minmax = minmaxSettings();
    minmax.minmax.maxIterations = kIterations;
    const auto statusOn = [](volshadow::FrameInputs& in) { in.output.statusInScatterAlpha = true; };
    const HostFrame host = renderThroughHost(context(), s, {"d32"}, minmax, {.tweak = statusOn});
    ASSERT_TRUE(own.minmax.has_value());
    ASSERT_EQ(host.scatterAlpha.size(), own.minmax->status.size());
    size_t same = 0;
    size_t counts[3] = {0, 0, 0};
    for (size_t p = 0; p < host.scatterAlpha.size(); ++p) {
        const float a = host.scatterAlpha[p];
        ASSERT_TRUE(a == 0.0f || a == 1.0f || a == 2.0f) << "pixel " << p << ": " << a;
        same += uint8_t(a) == own.minmax->status[p] ? 1 : 0;
        ++counts[size_t(a)];
    }
    std::cout << "status: " << same << " of " << host.scatterAlpha.size()
              << " pixels as the own renderer's; marched " << counts[0] << ", traversed "
              << counts[1] << ", bound hit " << counts[2] << "\n";
    EXPECT_GT(counts[0], 0u);
    EXPECT_GT(counts[1], 0u);
    EXPECT_GT(counts[2], 0u);
    EXPECT_EQ(same, host.scatterAlpha.size());
    // The ray march marches every pixel; without the flag alpha is 1.
    const HostFrame raymarched =
        renderThroughHost(context(), s, {"d32"}, raymarchSettings(), {.tweak = statusOn});
    const HostFrame plain = renderThroughHost(context(), s, {"d32"}, minmaxSettings());
    EXPECT_TRUE(std::all_of(raymarched.scatterAlpha.begin(), raymarched.scatterAlpha.end(),
                            [](float a) { return a == 0.0f; }));
    EXPECT_TRUE(std::all_of(plain.scatterAlpha.begin(), plain.scatterAlpha.end(),
                            [](float a) { return a == 1.0f; }));
}

/// Expects update() with one field broken to throw volshadow::Error naming that field.
void expectFieldError(vk::Context& context, const scene::Scene& s, const std::string& field,
                      const std::function<void(volshadow::FrameInputs&)>& tweak) {
    try {
        renderThroughHost(context, s, {"d32"}, raymarchSettings(), {.tweak = tweak});
        ADD_FAILURE() << field << ": no error";
    } catch (const volshadow::Error& e) {
        EXPECT_EQ(e.field(), field) << e.what();
        EXPECT_FALSE(e.problem().empty()) << e.what();
        EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos)
            << "a command-line flag in an API error: " << e.what();
    }
}

TEST_F(HostApi, BadFieldsAreRefusedByName) {
    const scene::Scene spot = shipped("colonnade.gltf");
    using In = volshadow::FrameInputs;
    expectFieldError(context(), spot, "minmax.slices", [](In& in) {
        in.settings.method = volshadow::Method::Minmax;
        in.settings.minmax.slices = 0;
    });
    expectFieldError(context(), spot, "settings.raymarch.steps",
                     [](In& in) { in.settings.raymarch.steps = 0; });
    expectFieldError(context(), spot, "camera.projection",
                     [](In& in) { in.camera.projection[0] *= 2.0f; });
    expectFieldError(context(), spot, "camera.view", [](In& in) { in.camera.view[0] = 2.0f; });
    expectFieldError(context(), spot, "depth.format",
                     [](In& in) { in.depth.format = VK_FORMAT_R8G8B8A8_UNORM; });
    expectFieldError(context(), spot, "light.outerConeAngle",
                     [](In& in) { in.light.outerConeAngle = 1.55f; });
    expectFieldError(context(), spot, "light.direction", [](In& in) {
        in.light.direction = {0, 0, 0};
    });
    expectFieldError(context(), spot, "medium.g", [](In& in) { in.medium->g = 1.5f; });
    expectFieldError(context(), spot, "sceneBounds.max", [](In& in) {
        in.sceneBounds = volshadow::BoundsInput{{0, 0, 0}, {1, -1, 1}};
    });
    expectFieldError(context(), spot, "sceneBounds", [](In& in) {
        in.sceneBounds = volshadow::BoundsInput{{0, 0, 0}, {1, std::nanf(""), 1}};
    });
    expectFieldError(context(), spot, "shadowMap.size", [](In& in) { in.shadowMap.size = 3; });
    expectFieldError(context(), spot, "shadowMap.format", [](In& in) {
        in.shadowMap.kind = volshadow::ShadowMapKind::Distance;  // the map given is D32
    });
    expectFieldError(context(), spot, "output.format",
                     [](In& in) { in.output.format = VK_FORMAT_D32_SFLOAT; });
}

TEST_F(HostApi, APassFormForAnUnknownPassOrTheTransferFormIsRefused) {
    const scene::Scene spot = shipped("colonnade.gltf");
    using In = volshadow::FrameInputs;
    // The graph's pass name is not the --pass-form name.
    expectFieldError(context(), spot, "settings.passForms", [](In& in) {
        in.settings.method = volshadow::Method::Minmax;
        in.settings.passForms["minmax scatter"] = volshadow::PassForm::Compute;
    });
    expectFieldError(context(), spot, "settings.passForms", [](In& in) {
        in.settings.passForms["raymarch"] = volshadow::PassForm::Transfer;
    });
    expectFieldError(context(), spot, "settings.passForms",
                     [](In& in) { in.settings.path = volshadow::PassForm::Transfer; });
}

TEST_F(HostApi, AMissingExtensionOrFeatureIsNamed) {
    const std::unique_ptr<HostDeviceState> host = hostDeviceOf(context());
    const std::vector<const char*> none;
    volshadow::HostDevice noExtension = host->device;
    noExtension.enabledExtensions = none;
    try {
        (void)volshadow::Volumetrics::create({.device = noExtension});
        ADD_FAILURE() << "no error without the push-descriptor extension";
    } catch (const volshadow::Error& e) {
        EXPECT_NE(std::string(e.what()).find(VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME),
                  std::string::npos)
            << e.what();
    }
    vk::RequiredFeatureChain features;
    features.v13.synchronization2 = VK_FALSE;
    volshadow::HostDevice noFeature = host->device;
    noFeature.enabledFeatures = &features.features;
    try {
        (void)volshadow::Volumetrics::create({.device = noFeature});
        ADD_FAILURE() << "no error without synchronization2";
    } catch (const volshadow::Error& e) {
        EXPECT_NE(std::string(e.what()).find("synchronization2"), std::string::npos) << e.what();
    }
}

/// Allocation callbacks that count what is outstanding.
struct CountingAllocator {
    std::atomic<int64_t> allocations{0};
    std::atomic<int64_t> outstanding{0};
    VkAllocationCallbacks callbacks{};

    CountingAllocator() {
        callbacks.pUserData = this;
        callbacks.pfnAllocation = [](void* user, size_t size, size_t alignment,
                                     VkSystemAllocationScope) -> void* {
            auto* self = static_cast<CountingAllocator*>(user);
            ++self->allocations;
            ++self->outstanding;
            return std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
        };
        callbacks.pfnReallocation = [](void* user, void* original, size_t size, size_t alignment,
                                       VkSystemAllocationScope) -> void* {
            auto* self = static_cast<CountingAllocator*>(user);
            if (size == 0) {
                if (original) {
                    --self->outstanding;
                }
                std::free(original);
                return nullptr;
            }
            // The old size is unknown here: a moving reallocation copies via realloc.
            void* moved = std::realloc(original, size);
            if (moved && reinterpret_cast<uintptr_t>(moved) % alignment != 0) {
                void* aligned =
                    std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
                std::memcpy(aligned, moved, size);
                std::free(moved);
                moved = aligned;
            }
            if (!original && moved) {
                ++self->allocations;
                ++self->outstanding;
            }
            return moved;
        };
        callbacks.pfnFree = [](void* user, void* memory) {
            if (memory) {
                --static_cast<CountingAllocator*>(user)->outstanding;
            }
            std::free(memory);
        };
    }
};

TEST_F(HostApi, TheHostsAllocatorServesEverythingAndGetsItAllBack) {
    CountingAllocator counting;
    const volshadow::Settings minmax = minmaxSettings();
    const HostFrame frame = renderThroughHost(context(), shipped("colonnade.gltf"), {"d32"}, minmax,
                                              {.allocator = &counting.callbacks});
    EXPECT_EQ(countNonFinite(frame.scatter), 0u);
    std::cout << "host allocator: " << counting.allocations << " allocations\n";
    EXPECT_GT(counting.allocations.load(), 0);
    EXPECT_EQ(counting.outstanding.load(), 0);
}

TEST_F(HostApi, TheCompositeIntoTheHostsColourIsSurfaceTimesTransmittancePlusScatter) {
    const glm::vec3 surface(0.25f, 0.5f, 1.0f);
    for (const char* name : {"colonnade.gltf", "window_room.gltf", "canopy.gltf"}) {
        const scene::Scene s = shipped(name);
        for (const volshadow::Settings& settings : {raymarchSettings(), minmaxSettings()}) {
            const HostFrame images = renderThroughHost(context(), s, {"d32"}, settings);
            for (Way way : {Way::Record, Way::Plan}) {
                const HostFrame composite = renderThroughHost(
                    context(), s, {"d32"}, settings, {.way = way, .compositeOver = surface});
                EXPECT_EQ(countNonFinite(composite.color), 0u);
                FloatImage expected = images.scatter;
                for (size_t i = 0; i < expected.data.size(); ++i) {
                    expected.data[i] += surface[int(i % 3)] * images.transmittance.data[i];
                }
                const ImageDiff diff = compareImages(composite.color, expected);
                std::cout << name << ": composite rel L1 " << diff.relativeL1 << " max "
                          << diff.maxAbs << "\n";
                // Two blended draws each round to RGBA16F (11 bits, a mean rounding of about
                // 2^-12 = 2.4e-4 relative each): 5e-4 to 6.6e-4 measured; 1.5e-3, 2.3x.
                EXPECT_LT(diff.relativeL1, 1.5e-3) << name;
            }
        }
    }
}

TEST_F(HostApi, AMediumThatOnlyAbsorbsRunsNoScatteringPass) {
    // sigma_s = 0 (docs/architecture.md, "Simulate only what the scene calls for"): no
    // scattering pass, a black scatter image, the transmittance as volshadow's own renderer
    // gives it, and the composite one multiplying draw.
    scene::Scene s = shipped("colonnade.gltf");
    s.medium->sigmaA += s.medium->sigmaS;
    s.medium->sigmaS = glm::dvec3(0.0);
    render::Renderer renderer(context(), s);
    const FloatImage ownT = renderer.render(ownSettings(render::Aov::Transmittance)).image;
    const glm::vec3 surface(0.25f, 0.5f, 1.0f);
    for (const volshadow::Settings& settings : {raymarchSettings(), minmaxSettings()}) {
        const HostFrame host = renderThroughHost(context(), s, {"d32"}, settings);
        for (const std::string& pass : host.passes) {
            EXPECT_TRUE(pass.find("raymarch") == std::string::npos &&
                        pass.find("minmax") == std::string::npos && !pass.starts_with("rectify") &&
                        pass.find("prefix") == std::string::npos && pass != "upload svd tables")
                << pass;
        }
        EXPECT_EQ(countNonFinite(host.transmittance), 0u);
        EXPECT_EQ(*std::max_element(host.scatter.data.begin(), host.scatter.data.end()), 0.0f);
        const ImageDiff diffT = compareImages(host.transmittance, ownT);
        std::cout << "sigma_s 0: host vs own transmittance rel L1 " << diffT.relativeL1 << "\n";
        EXPECT_LT(diffT.relativeL1, 1.5e-5);  // 2.6e-6 measured; StandardD32...'s bound
        const HostFrame composite =
            renderThroughHost(context(), s, {"d32"}, settings, {.compositeOver = surface});
        EXPECT_EQ(countNonFinite(composite.color), 0u);
        FloatImage expected = host.transmittance;
        for (size_t i = 0; i < expected.data.size(); ++i) {
            expected.data[i] *= surface[int(i % 3)];
        }
        const ImageDiff diff = compareImages(composite.color, expected);
        std::cout << "sigma_s 0: composite rel L1 " << diff.relativeL1 << "\n";
        // One blended draw rounding to RGBA16F (about 2^-12 relative): 3.8e-4 measured; 1e-3.
        EXPECT_LT(diff.relativeL1, 1e-3);
    }
}

}  // namespace
}  // namespace vs::test
