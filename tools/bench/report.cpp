#include "report.hpp"

#include <algorithm>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace vs::bench {

namespace {

std::string percent(double relative) {
    return fmt::format("{:.3g}%", relative * 100.0);
}

std::string share(size_t count, size_t total) {
    return total == 0 ? std::string("-")
                      : fmt::format("{} ({:.2g}%)", count, 100.0 * double(count) / double(total));
}

std::string stepsCell(const SceneResult& r) {
    if (!r.reached) {
        return fmt::format("> {} (not reached)", r.raymarchSteps);
    }
    // The search starts at minSteps, so reaching it there only bounds the answer.
    return r.atFloor ? fmt::format("<= {}", r.raymarchSteps) : fmt::format("{}", r.raymarchSteps);
}

std::string ratioCell(double raymarchMs, double minmaxMs, bool lowerBound) {
    return fmt::format("{}{:.1f}x", lowerBound ? ">= " : "", raymarchMs / minmaxMs);
}

std::optional<double> passMs(const MethodTiming& timing, const std::string& name) {
    for (const vk::PassTime& pass : timing.passes) {
        if (pass.name == name) {
            return pass.ms;
        }
    }
    return std::nullopt;
}

/// Every min-max pass name of every scene, each scene's order kept: a pass only one scene has
/// (a cube face, the prefix sums of a spot light) goes after that scene's previous pass.
std::vector<std::string> passRows(const std::vector<SceneResult>& results, size_t form) {
    std::vector<std::string> rows;
    for (const SceneResult& r : results) {
        auto insertAt = rows.begin();
        for (const vk::PassTime& pass : r.minmax[form].timing.passes) {
            auto found = std::find(rows.begin(), rows.end(), pass.name);
            if (found == rows.end()) {
                found = rows.insert(insertAt, pass.name);
            }
            insertAt = found + 1;
        }
    }
    return rows;
}

nlohmann::json minmaxReportJson(const render::MinmaxReport& report) {
    return {{"terms", report.terms},
            {"residual", report.residual},
            {"pixels", report.pixels},
            {"bound_hits", report.boundHits},
            {"marched_pixels", report.marchedPixels}};
}

nlohmann::json timingJson(const MethodTiming& timing) {
    nlohmann::json passes = nlohmann::json::array();
    for (const vk::PassTime& pass : timing.passes) {
        passes.push_back(
            {{"name", pass.name}, {"ms", pass.ms}, {"scatter", isScatterPass(pass.name)}});
    }
    return {{"passes", passes}, {"scatter_ms", timing.scatterMs}, {"frame_ms", timing.frameMs}};
}

/// "a / b" of one value per form, e.g. the forms' errors.
template <typename Cell>
std::string perForm(const SceneResult& r, Cell cell) {
    std::string out;
    for (const FormResult& form : r.minmax) {
        out += (out.empty() ? "" : " / ") + cell(form);
    }
    return out;
}

/// "fragment / compute", the order of the per-form cells.
std::string formNames(const BenchConfig& c) {
    std::string out;
    for (const fg::PassForm form : c.forms) {
        out += (out.empty() ? "" : " / ") + std::string(toString(form));
    }
    return out;
}

/// The per-pass table of one form: a row per pass, a column per scene.
std::string passTable(const std::vector<SceneResult>& results, size_t form) {
    std::string out = "| pass |";
    std::string rule = "| --- |";
    for (const SceneResult& r : results) {
        out += fmt::format(" {} |", r.name);
        rule += " ---: |";
    }
    out += "\n" + rule + "\n";
    for (const std::string& name : passRows(results, form)) {
        out += fmt::format("| {}{} |", name, isScatterPass(name) ? " *" : "");
        for (const SceneResult& r : results) {
            const std::optional<double> ms = passMs(r.minmax[form].timing, name);
            out += ms ? fmt::format(" {:.2f} |", *ms) : std::string(" - |");
        }
        out += "\n";
    }
    out += "| scattering part |";
    for (const SceneResult& r : results) {
        out += fmt::format(" {:.2f} |", r.minmax[form].timing.scatterMs);
    }
    out += "\n| frame |";
    for (const SceneResult& r : results) {
        out += fmt::format(" {:.2f} |", r.minmax[form].timing.frameMs);
    }
    // What the frame did besides traversing: marched pixels and bound hits cost a ray march.
    out += "\n| SVD terms |";
    for (const SceneResult& r : results) {
        out += fmt::format(" {} |", r.minmax[form].atTimingSize.terms);
    }
    out += "\n| pixels marched near the epipole |";
    for (const SceneResult& r : results) {
        const render::MinmaxReport& m = r.minmax[form].atTimingSize;
        out += fmt::format(" {} |", share(m.marchedPixels, m.pixels));
    }
    out += "\n| traversals at the iteration bound |";
    for (const SceneResult& r : results) {
        const render::MinmaxReport& m = r.minmax[form].atTimingSize;
        out += fmt::format(" {} |", share(m.boundHits, m.pixels));
    }
    out += "\n";
    return out;
}

/// Each form's error, timing and ratios to the ray march.
nlohmann::json formsJson(const SceneResult& r) {
    nlohmann::json forms = nlohmann::json::array();
    for (const FormResult& f : r.minmax) {
        forms.push_back({{"form", toString(f.form)},
                         {"error", f.error},
                         {"timing", timingJson(f.timing)},
                         {"at_error_size", minmaxReportJson(f.atErrorSize)},
                         {"at_timing_size", minmaxReportJson(f.atTimingSize)},
                         {"ratio_scatter", r.raymarch.scatterMs / f.timing.scatterMs},
                         {"ratio_frame", r.raymarch.frameMs / f.timing.frameMs}});
    }
    return forms;
}

}  // namespace

std::string markdownReport(const RunInfo& info, const std::vector<SceneResult>& results) {
    const BenchConfig& c = info.config;
    std::string out;
    out += fmt::format("Device: {}\n\n    {}\n\n", info.device, info.command);
    if (info.loadAtStart >= 0.0 && info.loadAtEnd >= 0.0) {
        out += fmt::format("Load average (1 min) at start / end: {:.2f} / {:.2f} on {} CPUs.\n\n",
                           info.loadAtStart, info.loadAtEnd, info.cpus);
    }
    out += fmt::format(
        "Error: relative L1 of the scatter AOV at {}x{} against the CPU reference on the same "
        "{} shadow map. Time: {} at {}x{}, {} shadow map, median of {} frames after a "
        "warm-up frame. Incremental integration: the same error, and the wall ms and CPU ms "
        "(all threads) of the method itself on {} threads (no readback), medians of {} runs "
        "after a warm-up run.\n\n",
        c.errorSize.width, c.errorSize.height, c.shadowSize,
        c.passClock == fg::PassClock::Wall
            ? "ms per pass on the wall clock, each pass submitted alone and waited for (its "
              "submission included)"
            : "GPU ms per pass from timestamps",
        c.timingSize.width, c.timingSize.height, c.shadowSize, c.frames, c.cpuThreads, c.frames);
    const std::string forms = formNames(c);
    out += fmt::format(
        "Min-max runs every pass in each form ({}) with its own renderer, timed in {} rounds "
        "that alternate the forms (each pass's median over the rounds of the per-round "
        "medians); the ray march's steps at equal error reach the smallest of the forms' "
        "errors, and each form's ratio is the march's time over that form's.\n\n",
        forms, c.rounds);
    out += fmt::format(
        "| scene | minmax error ({0}) | raymarch steps at equal error | raymarch error | minmax "
        "ms, scatter ({0}) | minmax ms, frame ({0}) | raymarch ms (scatter / frame) | ratio "
        "scatter ({0}) | ratio frame ({0}) | incremental error | incremental ms (wall / CPU) "
        "|\n",
        forms);
    out += "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const SceneResult& r : results) {
        out += fmt::format(
            "| {} ({}) | {} | {} | {} | {} | {} | {:.1f} / {:.1f} | {} | {} | {} | {:.1f} / "
            "{:.1f} |\n",
            r.name, r.light, perForm(r, [](const FormResult& f) { return percent(f.error); }),
            stepsCell(r), percent(r.raymarchError),
            perForm(r,
                    [](const FormResult& f) { return fmt::format("{:.1f}", f.timing.scatterMs); }),
            perForm(r, [](const FormResult& f) { return fmt::format("{:.1f}", f.timing.frameMs); }),
            r.raymarch.scatterMs, r.raymarch.frameMs,
            perForm(r,
                    [&](const FormResult& f) {
                        return ratioCell(r.raymarch.scatterMs, f.timing.scatterMs, !r.reached);
                    }),
            perForm(r,
                    [&](const FormResult& f) {
                        return ratioCell(r.raymarch.frameMs, f.timing.frameMs, !r.reached);
                    }),
            percent(r.incrementalError), r.incremental.totalMs, r.incremental.cpuMs);
    }
    // The forms' errors to more digits than the table's: they differ in the 7th.
    out += "\nMin-max error, relative L1, per form (" + forms + "):";
    for (const SceneResult& r : results) {
        out += fmt::format(" {} {};", r.name, perForm(r, [](const FormResult& f) {
                               return fmt::format("{:.9g}", f.error);
                           }));
    }
    out += "\n";
    for (size_t form = 0; form < c.forms.size(); ++form) {
        out += fmt::format("\nMin-max GPU ms per pass at {}x{}, {} form (* = scattering part):\n\n",
                           c.timingSize.width, c.timingSize.height, toString(c.forms[form]));
        out += passTable(results, form);
    }
    return out;
}

std::string jsonReport(const RunInfo& info, const std::vector<SceneResult>& results) {
    const BenchConfig& c = info.config;
    nlohmann::json scenes = nlohmann::json::array();
    for (const SceneResult& r : results) {
        nlohmann::json trials = nlohmann::json::array();
        for (const StepsTrial& t : r.trials) {
            trials.push_back({{"steps", t.steps}, {"error", t.error}});
        }
        scenes.push_back({{"scene", r.name},
                          {"light", r.light},
                          {"minmax_error", r.minmaxError},
                          {"minmax_forms", formsJson(r)},
                          {"raymarch_steps", r.raymarchSteps},
                          {"raymarch_steps_reached", r.reached},
                          {"raymarch_steps_at_search_floor", r.atFloor},
                          {"raymarch_error", r.raymarchError},
                          {"step_search", trials},
                          {"raymarch", timingJson(r.raymarch)},
                          {"incremental_error", r.incrementalError},
                          {"incremental",
                           {{"wall_ms", r.incremental.totalMs},
                            {"wall_setup_ms", r.incremental.setupMs},
                            {"cpu_ms", r.incremental.cpuMs},
                            {"fallback_cpu_ms", r.incremental.fallbackCpuMs},
                            {"marched_pixels", r.incremental.marchedPixels},
                            {"pixels", r.incremental.pixels}}},
                          {"reference_seconds", r.referenceSeconds},
                          {"step_search_seconds", r.searchSeconds}});
    }
    const nlohmann::json json{
        {"device", info.device},
        {"command", info.command},
        {"load_average_start", info.loadAtStart},
        {"load_average_end", info.loadAtEnd},
        {"cpus", info.cpus},
        {"error_metric", "relative L1 of the scatter AOV against the CPU reference"},
        {"error_size", {c.errorSize.width, c.errorSize.height}},
        {"timing_size", {c.timingSize.width, c.timingSize.height}},
        {"shadow_size", c.shadowSize},
        {"frames", c.frames},
        {"rounds", c.rounds},
        {"forms", formNames(c)},
        {"cpu_threads", c.cpuThreads},
        {"statistic", "median after a warm-up frame"},
        {"step_search", {{"min", c.minSteps}, {"max", c.maxSteps}}},
        {"scenes", scenes}};
    return json.dump(2) + "\n";
}

}  // namespace vs::bench
