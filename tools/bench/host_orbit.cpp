// volshadow-host-orbit: what the host-facing library costs a host per frame. For each shipped
// scene and method, the camera swings along an arc around what it looks at for --frames
// frames; each frame the host (tools/host_stand_in) rasterises its depth buffer, then calls
// Volumetrics::update and ::record, alternating two frame slots. Reported: the CPU ms of
// update and record (the first frame apart: it builds pipelines and tables), median and
// worst, and the GPU ms of the recorded passes (timestamps around record), median. Then the
// camera holds still for --still-frames frames: what a frame costs when nothing moved (the
// SVD tables come from the cache, nothing is uploaded). The light stands still throughout,
// so the host hands its shadow map over with one contentVersion and volshadow resamples it
// once per slot. See docs/results.md, "Host API: CPU cost per frame".

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"
#include "host_stand_in/host_raster.hpp"
#include "passes/gpu_scene.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/light_projection.hpp"
#include "vk/context.hpp"
#include "vk/device_requirements.hpp"
#include "vk/gpu_timer.hpp"
#include "volshadow/volshadow.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
    std::string scenes = VOLSHADOW_SCENES_DIR;
    std::vector<std::string> only;
    uint32_t width = 512;
    uint32_t height = 512;
    uint32_t shadowSize = 1024;
    uint32_t frames = 100;
    uint32_t stillFrames = 20;
    double arcDegrees = 30.0;
    std::string device;
};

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

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

double worst(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

struct Costs {
    double firstCpuMs = 0.0;
    std::vector<double> updateMs, recordMs, cpuMs, gpuMs;
    uint32_t tablesRecomputed = 0, tablesUploaded = 0, shadowResampled = 0;
    std::vector<double> stillCpuMs, stillGpuMs;  ///< the frames after the arc
    uint32_t stillTablesRecomputed = 0, stillTablesUploaded = 0;
};

/// Standard-Z Vulkan perspective (y down), as a typical host's.
glm::dmat4 projectionOf(const vs::scene::Camera& camera, double aspect) {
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

Costs orbit(vs::vk::Context& context, const vs::scene::Scene& s, volshadow::Method method,
            const Options& o) {
    const vs::passes::GpuScene gpu(context, s);
    vs::vk::RequiredFeatureChain features;
    const volshadow::HostDevice device{.instance = context.instance(),
                                       .physicalDevice = context.physicalDevice(),
                                       .device = context.device(),
                                       .queue = context.queue(),
                                       .queueFamily = context.queueFamily(),
                                       .allocator = nullptr,
                                       .enabledExtensions = vs::vk::requiredDeviceExtensions(),
                                       .enabledFeatures = &features.features};
    const auto volumetrics =
        volshadow::Volumetrics::create({.device = device, .framesInFlight = 2});

    // The light stands still: the host renders its map once, in volshadow's layout.
    const vs::scene::LightProjection lightProjection = vs::scene::makeLightProjection(s);
    std::vector<glm::mat4> shadowVps(
        lightProjection.viewProjection.begin(),
        lightProjection.viewProjection.begin() + lightProjection.faces);
    const auto shadow =
        s.hasGeometry() ? vs::host_stand_in::rasterDepth(context, gpu, shadowVps, o.shadowSize,
                                                         o.shadowSize, VK_FORMAT_D32_SFLOAT, false)
                        : nullptr;

    const vs::vk::ImageDesc outputDesc{
        .width = o.width, .height = o.height, .format = VK_FORMAT_R16G16B16A16_SFLOAT};
    const VkImageUsageFlags usage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    vs::vk::Image scatter(context, outputDesc, usage);
    vs::vk::Image transmittance(context, outputDesc, usage);
    vs::vk::GpuTimer timer(context, 4);

    // The arc: the camera turns about the vertical through the point it looks at.
    const glm::dvec3 target = s.camera.position + 10.0 * s.camera.forward;
    const glm::dvec3 axis = glm::normalize(s.camera.up);
    Costs costs;
    for (uint32_t frame = 0; frame < o.frames + o.stillFrames; ++frame) {
        const bool still = frame >= o.frames;
        const uint32_t pose = std::min(frame, o.frames - 1);
        const double t = o.frames > 1 ? double(pose) / double(o.frames - 1) - 0.5 : 0.0;
        const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(o.arcDegrees) * t, axis);
        const glm::dvec3 eye =
            target + glm::dvec3(turn * glm::dvec4(s.camera.position - target, 0));
        const glm::dmat4 view = glm::lookAt(eye, target, s.camera.up);
        const glm::dmat4 projection = projectionOf(s.camera, double(o.width) / o.height);
        const glm::mat4 viewProjection(projection * view);
        const auto depth = vs::host_stand_in::rasterDepth(
            context, gpu, {&viewProjection, 1}, o.width, o.height, VK_FORMAT_D32_SFLOAT, false);

        volshadow::FrameInputs in;
        in.camera = {toArray(view), toArray(projection), float(s.camera.znear),
                     float(s.camera.zfar)};
        in.depth = {.format = VK_FORMAT_D32_SFLOAT, .width = o.width, .height = o.height};
        const vs::scene::Light& l = s.light;
        in.light = {.type = l.type,
                    .position = toArray(l.position),
                    .direction = toArray(l.direction),
                    .up = toArray(l.up),
                    .intensity = toArray(l.intensity),
                    .innerConeAngle = float(l.innerConeAngle),
                    .outerConeAngle = float(l.outerConeAngle)};
        in.shadowMap.present = shadow != nullptr;
        in.shadowMap.size = o.shadowSize;
        in.shadowMap.contentVersion = 1;  // rendered once: the light never moves
        for (size_t k = 0; k < shadowVps.size(); ++k) {
            in.shadowMap.viewProjection[k] = toArray(glm::dmat4(shadowVps[k]));
        }
        if (s.medium) {
            in.medium = volshadow::MediumInput{toArray(s.medium->sigmaS), toArray(s.medium->sigmaA),
                                               float(s.medium->g)};
        }
        if (!s.bounds.empty) {
            in.sceneBounds = volshadow::BoundsInput{toArray(s.bounds.min), toArray(s.bounds.max)};
        }
        in.settings.method = method;
        const uint32_t slot = frame % 2;

        const Clock::time_point updateStart = Clock::now();
        volumetrics->update(slot, in);
        const double updateMs = msSince(updateStart);
        double recordMs = 0.0;
        const volshadow::FrameImages images{
            .depth = {depth->handle(), depth->view()},
            .shadowMap = shadow ? volshadow::ImageBinding{shadow->handle(), shadow->view(),
                                                          shadow->physical().subresourceViews}
                                : volshadow::ImageBinding{},
            .scatter = {scatter.handle(), scatter.view()},
            .transmittance = {transmittance.handle(), transmittance.view()}};
        context.submitAndWait([&](VkCommandBuffer cmd) {
            timer.reset(cmd);
            timer.begin(cmd, "volumetrics", false);
            const Clock::time_point recordStart = Clock::now();
            volumetrics->record(cmd, slot, images);
            recordMs = msSince(recordStart);
            timer.end(cmd);
        });
        const double gpuMs = timer.results().front().ms;
        const volshadow::FrameReport report = volumetrics->report(slot);
        if (still) {
            costs.stillCpuMs.push_back(updateMs + recordMs);
            costs.stillGpuMs.push_back(gpuMs);
            costs.stillTablesRecomputed += report.tablesRecomputed ? 1 : 0;
            costs.stillTablesUploaded += report.tablesUploaded ? 1 : 0;
            continue;
        }
        costs.tablesRecomputed += report.tablesRecomputed ? 1 : 0;
        costs.tablesUploaded += report.tablesUploaded ? 1 : 0;
        costs.shadowResampled += report.shadowMapResampled ? 1 : 0;
        if (frame == 0) {
            costs.firstCpuMs = updateMs + recordMs;
            continue;
        }
        costs.updateMs.push_back(updateMs);
        costs.recordMs.push_back(recordMs);
        costs.cpuMs.push_back(updateMs + recordMs);
        costs.gpuMs.push_back(gpuMs);
    }
    return costs;
}

int run(const Options& o) {
    if (o.frames < 2) {
        vs::fail("--frames {}: must be at least 2 (the first frame is reported apart)", o.frames);
    }
    std::vector<std::string> names = o.only;
    if (names.empty()) {
        names = {"colonnade", "window_room", "projector", "canopy", "unshadowed"};
    }
    vs::vk::Context context(vs::vk::ContextOptions{.validate = false, .device = o.device});
    fmt::print(
        "Device: {}. {}x{}, shadow map {}, {} frames along a {} degree arc, two frame "
        "slots, frames submitted one at a time; then {} frames with the camera still.\n\n",
        context.properties().deviceName, o.width, o.height, o.shadowSize, o.frames, o.arcDegrees,
        o.stillFrames);
    fmt::print(
        "| scene | method | first frame CPU ms | update ms median / worst | record ms median "
        "/ worst | CPU ms median / worst | GPU ms median | tables computed / uploaded | shadow "
        "map resampled | still: CPU ms median / worst | still: GPU ms median | still: tables "
        "computed / uploaded |\n");
    fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& name : names) {
        const std::filesystem::path file = std::filesystem::path(o.scenes) / (name + ".gltf");
        const vs::scene::Scene s = vs::scene::loadScene(file.string());
        for (volshadow::Method method : {volshadow::Method::Minmax, volshadow::Method::Raymarch}) {
            const Costs c = orbit(context, s, method, o);
            fmt::print(
                "| {} | {} | {:.2f} | {:.3f} / {:.3f} | {:.3f} / {:.3f} | {:.3f} / {:.3f} | "
                "{:.2f} | {} / {} of {} | {} of {} | {:.3f} / {:.3f} | {:.2f} | {} / {} of {} |\n",
                name, volshadow::toString(method), c.firstCpuMs, median(c.updateMs),
                worst(c.updateMs), median(c.recordMs), worst(c.recordMs), median(c.cpuMs),
                worst(c.cpuMs), median(c.gpuMs), c.tablesRecomputed, c.tablesUploaded, o.frames,
                c.shadowResampled, o.frames, median(c.stillCpuMs), worst(c.stillCpuMs),
                median(c.stillGpuMs), c.stillTablesRecomputed, c.stillTablesUploaded,
                o.stillFrames);
            std::fflush(stdout);
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        Options o;
        CLI::App app{
            "volshadow-host-orbit: the host API's CPU cost per frame (update + record) next to "
            "its GPU time, on each shipped scene, along a camera arc.\n"
            "Exit codes: 0 success; 1 bad input or a rendering failure; 2 malformed command "
            "line."};
        app.add_option("--scenes", o.scenes, "folder of the shipped scenes")->capture_default_str();
        app.add_option("--only", o.only, "run only this scene (repeatable), e.g. --only colonnade");
        app.add_option("--width", o.width, "image width")->capture_default_str();
        app.add_option("--height", o.height, "image height")->capture_default_str();
        app.add_option("--shadow-size", o.shadowSize, "shadow map side")->capture_default_str();
        app.add_option("--frames", o.frames, "frames along the arc")->capture_default_str();
        app.add_option("--arc", o.arcDegrees, "degrees the camera turns")->capture_default_str();
        app.add_option("--still-frames", o.stillFrames,
                       "frames with the camera still after the arc")
            ->capture_default_str();
        app.add_option("--device", o.device, "Vulkan device by index or name substring");
        try {
            app.parse(argc, argv);
        } catch (const CLI::ParseError& e) {
            return app.exit(e) == 0 ? 0 : 2;
        }
        return run(o);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volshadow-host-orbit: error: %s\n", e.what());
    }
    return 1;
}
