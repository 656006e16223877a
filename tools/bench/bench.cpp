#include "bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "core/error.hpp"
#include "image/compare.hpp"
#include "render/quality.hpp"
#include "render/renderer.hpp"
#include "scene/gltf_loader.hpp"

namespace vs::bench {

namespace {

using Clock = std::chrono::steady_clock;

/// The settings of `volshadow render --quality balanced` (its default) for min-max.
render::RenderSettings balancedSettings() {
    render::RenderSettings s;
    render::applyQuality(
        s, render::qualitySettings(render::Method::Minmax, render::Quality::Balanced));
    return s;
}

}  // namespace

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

MethodTiming summarise(std::vector<vk::PassTime> passes) {
    MethodTiming timing;
    for (const vk::PassTime& pass : passes) {
        timing.frameMs += pass.ms;
        if (isScatterPass(pass.name)) {
            timing.scatterMs += pass.ms;
        }
    }
    timing.passes = std::move(passes);
    return timing;
}

std::vector<vk::PassTime> medianOverRounds(const std::vector<std::vector<vk::PassTime>>& rounds) {
    // Every pass of every round, each round's order kept (a pass only the first round runs,
    // the tables' upload, sits where it ran); a round without a pass counts it as 0 ms.
    std::vector<vk::PassTime> out;
    for (const std::vector<vk::PassTime>& round : rounds) {
        auto insertAt = out.begin();
        for (const vk::PassTime& pass : round) {
            auto found = std::find_if(out.begin(), out.end(),
                                      [&](const vk::PassTime& p) { return p.name == pass.name; });
            if (found == out.end()) {
                found = out.insert(insertAt, {pass.name, 0.0});
            }
            insertAt = found + 1;
        }
    }
    for (vk::PassTime& pass : out) {
        std::vector<double> ms;
        for (const std::vector<vk::PassTime>& round : rounds) {
            const auto found = std::find_if(round.begin(), round.end(), [&](const vk::PassTime& p) {
                return p.name == pass.name;
            });
            ms.push_back(found == round.end() ? 0.0 : found->ms);
        }
        std::sort(ms.begin(), ms.end());
        const size_t n = ms.size();
        pass.ms = n % 2 == 1 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    }
    return out;
}

double relativeError(const FloatImage& image, const FloatImage& reference) {
    return compareImages(image, reference).relativeL1;
}

bool isScatterPass(const std::string& name) {
    // Every min-max pass but the tables' upload (a copy): "rectify", "rectify T", "minmax level
    // k", "minmax merge", the "prefix ..." passes, "minmax ray samples", "minmax
    // scatter", "minmax edge walks", "minmax unshadowed scatter", "epipole mask", "epipole
    // march".
    return name.starts_with("rectify") || name.starts_with("minmax ") ||
           name.starts_with("prefix ") || name.starts_with("epipole ") || name == "raymarch";
}

SceneResult measureScene(vk::Context& context, const std::filesystem::path& file,
                         const BenchConfig& config, const LogFn& log) {
    const scene::Scene scene = scene::loadScene(file);
    if (!scene.medium) {
        // Nothing scatters: both methods render black and there is no ratio to measure.
        fail("{}: the scene has no medium, so there is no scattering to compare", file.string());
    }
    SceneResult result;
    result.name = file.stem().string();
    result.light = scene::toString(scene.light.type);
    // A renderer per min-max form and one for the rest: a Renderer keeps the min-max frame
    // state of its last min-max frame and builds min-max passes again for a later --method
    // raymarch frame (renderer.cpp), so the ray march (and the CPU methods) get one that never
    // renders min-max, and each form keeps its own state across its frames.
    if (config.forms.empty()) {
        fail("no min-max form to measure");
    }
    render::Renderer marcher(context, scene);
    std::vector<std::unique_ptr<render::Renderer>> minmaxRenderers;
    for (size_t i = 0; i < config.forms.size(); ++i) {
        minmaxRenderers.push_back(std::make_unique<render::Renderer>(context, scene));
    }

    // Min-max as `volshadow render` runs it: the balanced preset (the library's defaults but
    // for a directional light's columns and the automatic terms, render/quality.cpp).
    render::RenderSettings errorSettings = balancedSettings();
    errorSettings.width = config.errorSize.width;
    errorSettings.height = config.errorSize.height;
    errorSettings.shadowSize = config.shadowSize;
    errorSettings.aov = render::Aov::Scatter;

    Clock::time_point start = Clock::now();
    render::RenderSettings s = errorSettings;
    s.method = render::Method::Reference;
    const FloatImage reference = marcher.render(s).image;
    result.referenceSeconds = secondsSince(start);
    log(fmt::format("{}: reference {}x{} in {:.1f} s", result.name, s.width, s.height,
                    result.referenceSeconds));

    s.method = render::Method::Minmax;
    for (size_t i = 0; i < config.forms.size(); ++i) {
        FormResult form;
        form.form = config.forms[i];
        s.path = form.form;
        const render::FrameResult minmaxFrame = minmaxRenderers[i]->render(s);
        form.error = relativeError(minmaxFrame.image, reference);
        form.atErrorSize = minmaxFrame.minmax.value_or(render::MinmaxReport{});
        log(fmt::format("{}: minmax ({}) error {:.4g}", result.name, toString(form.form),
                        form.error));
        if (!std::isfinite(form.error)) {
            fail(
                "{}: the min-max image ({} form) has NaN or infinite samples (or the reference "
                "is black)",
                result.name, toString(form.form));
        }
        result.minmaxError = i == 0 ? form.error : std::min(result.minmaxError, form.error);
        result.minmax.push_back(form);
    }
    s.path = fg::PassForm::Fragment;

    s.method = render::Method::Incremental;
    s.threads = config.cpuThreads;
    result.incrementalError = relativeError(marcher.render(s).image, reference);
    log(fmt::format("{}: incremental error {:.4g}", result.name, result.incrementalError));

    start = Clock::now();
    std::map<uint32_t, double> errors;  // the bisection revisits the bracket's ends
    auto errorAt = [&](uint32_t steps) {
        if (const auto found = errors.find(steps); found != errors.end()) {
            return found->second;
        }
        render::RenderSettings march = errorSettings;
        march.method = render::Method::Raymarch;
        march.steps = steps;
        const Clock::time_point trialStart = Clock::now();
        const double error = relativeError(marcher.render(march).image, reference);
        errors.emplace(steps, error);
        result.trials.push_back({steps, error});
        log(fmt::format("{}: raymarch {:>5} steps: error {:.4g} ({:.1f} s)", result.name, steps,
                        error, secondsSince(trialStart)));
        return error;
    };
    // Doubling brackets the answer between a failing and a passing count; bisection then finds
    // the boundary, assuming the error falls with the steps (it does, up to a shadow edge's
    // aliasing, which can make the found count a few steps off the true first crossing).
    uint32_t steps = config.minSteps;
    uint32_t failing = 0;
    while (errorAt(steps) > result.minmaxError && steps < config.maxSteps) {
        failing = steps;
        steps = std::min(steps * 2, config.maxSteps);
    }
    result.reached = errorAt(steps) <= result.minmaxError;
    result.atFloor = result.reached && failing == 0;
    if (result.reached && failing > 0) {
        uint32_t passing = steps;
        while (passing - failing > 1) {
            const uint32_t middle = failing + (passing - failing) / 2;
            if (errorAt(middle) <= result.minmaxError) {
                passing = middle;
            } else {
                failing = middle;
            }
        }
        steps = passing;
    }
    result.raymarchSteps = steps;
    result.raymarchError = errorAt(steps);
    result.searchSeconds = secondsSince(start);

    // The timed frames render the final image, so "frame" is everything a frame does:
    // shadow map, camera, scattering and composite.
    render::RenderSettings timed = balancedSettings();
    timed.width = config.timingSize.width;
    timed.height = config.timingSize.height;
    timed.shadowSize = config.shadowSize;
    timed.aov = render::Aov::Final;
    timed.method = render::Method::Minmax;
    timed.passClock = config.passClock;
    std::vector<std::vector<std::vector<vk::PassTime>>> rounds(config.forms.size());
    for (uint32_t round = 0; round < std::max(config.rounds, 1u); ++round) {
        for (size_t i = 0; i < config.forms.size(); ++i) {
            FormResult& form = result.minmax[i];
            timed.path = form.form;
            const render::FrameResult minmaxTimed =
                minmaxRenderers[i]->render(timed, config.frames);
            rounds[i].push_back(minmaxTimed.passes);
            form.atTimingSize = minmaxTimed.minmax.value_or(render::MinmaxReport{});
            const MethodTiming t = summarise(minmaxTimed.passes);
            log(fmt::format("{}: minmax ({}) {}x{} round {}: scatter {:.1f} ms, frame {:.1f} ms",
                            result.name, toString(form.form), timed.width, timed.height, round,
                            t.scatterMs, t.frameMs));
        }
    }
    for (size_t i = 0; i < config.forms.size(); ++i) {
        result.minmax[i].timing = summarise(medianOverRounds(rounds[i]));
    }
    timed.path = fg::PassForm::Fragment;
    timed.method = render::Method::Incremental;
    timed.threads = config.cpuThreads;
    result.incremental =
        marcher.render(timed, config.frames).incremental.value_or(minmax::IncrementalStats{});
    log(fmt::format("{}: incremental {}x{}: {:.1f} ms on the CPU ({} threads, {:.1f} CPU ms)",
                    result.name, timed.width, timed.height, result.incremental.totalMs,
                    config.cpuThreads, result.incremental.cpuMs));
    timed.method = render::Method::Raymarch;
    timed.steps = result.raymarchSteps;
    result.raymarch = summarise(marcher.render(timed, config.frames).passes);
    log(fmt::format("{}: raymarch {} steps {}x{}: scatter {:.1f} ms, frame {:.1f} ms", result.name,
                    timed.steps, timed.width, timed.height, result.raymarch.scatterMs,
                    result.raymarch.frameMs));
    return result;
}

}  // namespace vs::bench
