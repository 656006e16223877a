// `volshadow render`: renders a scene to an EXR or PNG image.

#include <chrono>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/atomic_write.hpp"
#include "core/error.hpp"
#include "image/image_io.hpp"
#include "options.hpp"
#include "render/renderer.hpp"
#include "viewer_options.hpp"

namespace vs::cli {

namespace {

struct RenderOptions {
    CommonOptions common;
    std::string output;
    std::string script;
    std::string framesOut;
    std::string timings;
    uint32_t repeat = 1;
    std::string passClock{fg::toString(fg::PassClock::Gpu)};
    float exposure = 1.0f;
};

std::string timingsJson(const render::FrameResult& result, const render::RenderSettings& s,
                        uint32_t repeat) {
    nlohmann::json passes = nlohmann::json::array();
    double total = 0.0;
    for (const vk::PassTime& pass : result.passes) {
        passes.push_back({{"name", pass.name}, {"ms", pass.ms}});
        total += pass.ms;
    }
    nlohmann::json json{{"passes", passes},
                        {"total_ms", total},
                        {"cpu_setup_ms", result.setupMs},
                        {"frames", repeat},
                        {"statistic", repeat > 1 ? "median" : "single"},
                        {"clock", std::string(fg::toString(s.passClock))},
                        {"method", render::toString(s.method)},
                        {"width", s.width},
                        {"height", s.height}};
    if (result.incremental) {
        const minmax::IncrementalStats& m = *result.incremental;
        json["incremental"] = {{"wall_ms", m.totalMs},
                               {"wall_setup_ms", m.setupMs},
                               {"cpu_ms", m.cpuMs},
                               {"fallback_cpu_ms", m.fallbackCpuMs},
                               {"threads", m.threads},
                               {"terms", m.terms},
                               {"svd_residual", m.residual},
                               {"pixels", m.pixels},
                               {"marched_pixels", m.marchedPixels}};
    }
    if (result.minmax) {
        const render::MinmaxReport& m = *result.minmax;
        json["minmax"] = {{"terms", m.terms},
                          {"svd_residual", m.residual},
                          {"pixels", m.pixels},
                          {"bound_hits", m.boundHits},
                          {"marched_pixels", m.marchedPixels}};
    }
    return json.dump(2) + "\n";
}

// `render --script FILE --frames-out DIR`: the viewer's frames (tools/viewer) without a window.
int runScript(RenderOptions& o) {
    if (!o.output.empty()) {
        fail("-o {}: with --script the frames go to --frames-out DIR", o.output);
    }
    if (o.framesOut.empty() && o.timings.empty()) {
        fail("--script {}: give --frames-out DIR (and/or --timings FILE.json) for its frames",
             o.script);
    }
    if (o.repeat != 1) {
        fail("--repeat {}: a script times every frame it plays", o.repeat);
    }
    viewer::RunOptions run = viewerRunOptions(o.common, o.script, o.framesOut, o.timings, "render");
    return viewer::runHeadless(run);
}

int run(RenderOptions& o) {
    if (!o.script.empty()) {
        return runScript(o);
    }
    if (!o.framesOut.empty()) {
        fail("--frames-out {}: goes with --script FILE (one image: -o)", o.framesOut);
    }
    if (o.output.empty()) {
        // A malformed command line, as when CLI11 required -o.
        fmt::print(stderr,
                   "volshadow: error: render: give -o OUT.exr|OUT.png, or --script FILE with "
                   "--frames-out DIR\n");
        return kExitUsage;
    }
    // Refuse an unusable output name before spending time on the frame.
    (void)imageFormatFor(o.output);
    if (!o.timings.empty() && std::filesystem::path(o.timings).extension() != ".json") {
        fail("--timings {}: the timings file must end in .json", o.timings);
    }
    if (o.repeat == 0) {
        fail("--repeat 0: must be at least 1");
    }
    render::RenderSettings settings = resolveSettings(o.common);
    // A PNG of the final image is tone-mapped on the GPU, by the tonemap pass.
    settings.display = imageFormatFor(o.output) == ImageFormat::Png;
    settings.exposure = o.exposure;
    settings.passClock = *fg::passClockNamed(o.passClock);  // checked by the option
    const scene::Scene scene = loadSceneWithOverrides(o.common, settings);
    vk::Context context(o.common.context);
    render::Renderer renderer(context, scene);

    const bool timed = !o.timings.empty();
    render::ProgressFn progress;
    if (settings.method == render::Method::Reference) {
        progress = [](size_t done, size_t total) {
            fmt::print(stderr, "\rreference: {}/{} rows", done, total);
            if (done == total) {
                fmt::print(stderr, "\n");
            }
        };
    }
    const render::FrameResult result = renderer.render(settings, timed ? o.repeat : 0, progress);
    if (result.referenceErrorEstimate) {
        fmt::print(stderr, "reference: error bound {:.3g} of the in-scattered radiance\n",
                   *result.referenceErrorEstimate);
    }
    if (result.minmax) {
        const render::MinmaxReport& m = *result.minmax;
        fmt::print(stderr,
                   "minmax: {} SVD terms (residual {:.2g}), {} of {} pixels hit the traversal "
                   "bound, {} ray-marched near the epipole\n",
                   m.terms, m.residual, m.boundHits, m.pixels, m.marchedPixels);
    }
    if (result.incremental) {
        const minmax::IncrementalStats& m = *result.incremental;
        fmt::print(stderr,
                   "incremental: {} SVD terms (residual {:.2g}), {} of {} pixels ray-marched near "
                   "the epipole, {:.1f} ms on the CPU ({} threads; {:.1f} CPU ms, {:.1f} of them "
                   "the near-epipole fallback's{})\n",
                   m.terms, m.residual, m.marchedPixels, m.pixels, m.totalMs, m.threads, m.cpuMs,
                   m.fallbackCpuMs,
                   timed ? fmt::format("; median of {}", o.repeat) : std::string());
    }
    if (!result.display.empty()) {
        // The tone curve maps NaN to black: check the linear image it came from instead.
        if (const size_t bad = countNonFinite(result.image); bad > 0) {
            fail("{}: {} NaN or infinite samples in the rendered image; nothing written", o.output,
                 bad);
        }
        writeSrgb8Png(o.output, settings.width, settings.height, result.display);
    } else {
        writeImage(o.output, result.image, PngOptions{.toneMap = {.exposure = o.exposure}});
    }
    if (timed) {
        writeTextFileAtomically(o.timings, timingsJson(result, settings, o.repeat));
    }
    if (context.validationEnabled() && context.validationLog().count() > 0) {
        fail("{} validation message(s) while rendering (see above)",
             context.validationLog().count());
    }
    return kExitOk;
}

}  // namespace

RunFn addRenderCommand(CLI::App& app) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* command = app.add_subcommand("render", "render a scene to an image");
    addCommonOptions(*command, options->common);
    command->add_option("-o,--output", options->output,
                        "output image: .exr (linear float32, channels R,G,B) or .png "
                        "(tone-mapped, sRGB); required unless --script");
    command->add_option("--script", options->script,
                        "render a camera/light path (the JSON of `volshadow view --script`) on "
                        "the viewer's per-frame path, without a window (methods raymarch, "
                        "minmax)");
    command->add_option("--frames-out", options->framesOut,
                        "with --script: write every frame into this folder as frame_NNNN.exr "
                        "(linear) and .png");
    command
        ->add_option(flagFor("--exposure", "exposure"), options->exposure,
                     "exposure before the PNG tone curve")
        ->capture_default_str();
    command->add_option("--timings", options->timings,
                        "write per-pass GPU times of the frame as JSON (after a warm-up frame); "
                        "--method incremental adds its CPU time; with --script, per-frame CPU "
                        "and GPU ms and the passes that ran");
    command
        ->add_option("--repeat", options->repeat,
                     "with --timings: time this many frames and report the median")
        ->capture_default_str();
    command
        ->add_option("--pass-clock", options->passClock,
                     "with --timings: gpu (timestamps around each pass in one submission) or "
                     "wall (each pass submitted alone, the CPU clock until the queue is idle; "
                     "lavapipe's timestamps miss most of a masked fragment pass)")
        ->check(CLI::IsMember(vs::fg::passClockNames()))
        ->capture_default_str();
    return [options] { return run(*options); };
}

}  // namespace vs::cli
