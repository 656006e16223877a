#include "sweep_command.hpp"

#include <filesystem>
#include <memory>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "core/atomic_write.hpp"
#include "core/error.hpp"
#include "minmax/incremental_integration.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/scene_completion.hpp"
#include "sweep_report.hpp"
#include "vk/context.hpp"

namespace vs::bench {

namespace {

struct SweepOptions {
    std::vector<std::string> scenes;
    std::string scenesDir = VOLSHADOW_SCENES_DIR;
    std::string out = "sweep";
    std::string errorSize = "128x128";
    std::string size = "512x512";
    uint32_t frames = SweepConfig{}.frames;
    uint32_t threads = render::defaultCpuThreads();
    std::vector<std::string> knobs;
    std::vector<std::string> methods;
    std::string light = "spot";
    bool dense = false;
    bool noGrid = false;
    bool noPresets = false;
    bool presetsOnly = false;
    bool list = false;
    std::string device;
};

struct SceneToRun {
    std::string name;  ///< the file's stem: the output's name
    std::filesystem::path file;
};

/// A shipped scene's name, or a glTF file.
SceneToRun resolveScene(const std::string& arg, const std::string& scenesDir) {
    if (isShippedScene(arg)) {
        return {arg, std::filesystem::path(scenesDir) / (arg + ".gltf")};
    }
    const std::filesystem::path file(arg);
    const std::string ext = file.extension().string();
    if ((ext == ".gltf" || ext == ".glb") && std::filesystem::is_regular_file(file)) {
        return {file.stem().string(), file};
    }
    fail("sweep: {}: neither a shipped scene ({}) nor a .gltf or .glb file", arg,
         shippedSceneList());
}

/// The file's scene, completed as `volshadow render` completes one (a framed camera when it
/// has none; `light` added when it has no light), and the viewer's fog when it has no medium:
/// a sweep measures scattering, so a scene needs some.
scene::Scene loadForSweep(const SceneToRun& s, const std::string& light, double aspect,
                          std::vector<std::string>& notes) {
    scene::SceneFile file = scene::loadSceneFile(s.file);
    scene::CompletionOptions completion;
    completion.aspect = aspect;
    if (file.lights.empty()) {
        completion.addLight = scene::lightTypeNamed(light);
    }
    scene::CompletedScene completed = scene::completeScene(std::move(file), completion);
    notes = completed.notes;
    if (!completed.scene.medium) {
        completed.scene.medium = scene::defaultFog(completed.scene.bounds);
        const scene::Medium& m = *completed.scene.medium;
        notes.push_back(fmt::format(
            "{}: no medium: the sweep adds a fog of sigma_s {:.4g} and sigma_a {:.4g} (g {}), "
            "scaled to the bounds",
            s.file.string(), m.sigmaS.x, m.sigmaA.x, m.g));
    }
    return std::move(completed.scene);
}

std::vector<render::Method> parseMethods(const std::vector<std::string>& names) {
    if (names.empty()) {
        return SweepKnobs{}.methods;
    }
    std::vector<render::Method> methods;
    for (const std::string& name : names) {
        if (name == "minmax") {
            methods.push_back(render::Method::Minmax);
        } else if (name == "raymarch") {
            methods.push_back(render::Method::Raymarch);
        } else if (name == "incremental") {
            methods.push_back(render::Method::Incremental);
        } else {
            fail("--methods {}: not a swept method (minmax, raymarch, incremental)", name);
        }
    }
    return methods;
}

int runSweep(const SweepOptions& o, const std::string& commandLine) {
    SweepRunInfo info;
    info.run.command = commandLine;
    info.run.cpus = std::thread::hardware_concurrency();
    info.config.errorSize = parseSize(o.errorSize, "--error-size");
    info.config.timingSize = parseSize(o.size, "--size");
    if (o.frames == 0) {
        fail("--frames 0: must be at least 1");
    }
    info.config.frames = o.frames;
    if (o.threads == 0 || o.threads > minmax::kMaxCpuThreads) {
        fail("--threads {}: must be between 1 and {}", o.threads, minmax::kMaxCpuThreads);
    }
    info.config.cpuThreads = o.threads;
    (void)scene::lightTypeNamed(o.light);

    SweepKnobs knobs = defaultKnobs(o.dense);
    for (const std::string& assignment : o.knobs) {
        knobs.set(assignment);
    }
    knobs.grid = !o.noGrid;
    knobs.presets = !o.noPresets;
    knobs.presetsOnly = o.presetsOnly;
    if (o.presetsOnly && o.noPresets) {
        fail("--presets-only and --no-presets: nothing would be measured");
    }
    knobs.methods = parseMethods(o.methods);
    info.knobs = describeKnobs(knobs);

    std::vector<SceneToRun> toRun;
    std::set<std::string> names;
    for (const std::string& arg : o.scenes) {
        toRun.push_back(resolveScene(arg, o.scenesDir));
        if (!names.insert(toRun.back().name).second) {
            fail("sweep: {}: a second scene named {} (the outputs are named by the file stem)", arg,
                 toRun.back().name);
        }
    }
    if (toRun.empty()) {
        for (const char* name : kShippedScenes) {
            toRun.push_back(resolveScene(name, o.scenesDir));
        }
    }
    // Every scene loads and every plan validates before the first frame: a bad input is
    // reported at once, not after half an hour of measuring.
    const double aspect =
        double(info.config.timingSize.width) / double(info.config.timingSize.height);
    std::vector<scene::Scene> scenes;
    std::vector<std::vector<std::string>> notes(toRun.size());
    std::vector<std::vector<SweepPoint>> plans;
    for (size_t i = 0; i < toRun.size(); ++i) {
        scenes.push_back(loadForSweep(toRun[i], o.light, aspect, notes[i]));
        plans.push_back(planSweep(knobs, traitsOf(scenes.back())));
        for (const std::string& note : notes[i]) {
            fmt::print(stderr, "volshadow-bench: {}\n", note);
        }
    }
    if (o.list) {
        for (size_t i = 0; i < toRun.size(); ++i) {
            fmt::print("{}: {} points\n", toRun[i].name, plans[i].size());
            for (const SweepPoint& p : plans[i]) {
                const render::RenderSettings& s = p.settings;
                fmt::print(
                    "  {} {}: shadow {} steps {} path {} slices {} columns {} terms {} "
                    "grid {} angle {} spacing {}\n",
                    render::toString(p.method), p.knobs, s.shadowSize, s.steps,
                    s.path == fg::PassForm::Compute ? "compute" : "fragment", s.minmax.slices,
                    s.minmax.columns, s.minmax.terms, s.minmax.gridBeta, s.minmax.epipoleAngle,
                    s.minmax.sampleSpacing);
            }
        }
        return kExitOk;
    }
    std::filesystem::create_directories(o.out);

    vk::Context context(vk::ContextOptions{.validate = false, .device = o.device});
    if (context.validationEnabled()) {
        fmt::print(stderr,
                   "volshadow-bench: warning: validation is on (VOLSHADOW_VALIDATE): "
                   "the timings include its overhead\n");
    }
    info.run.device = context.properties().deviceName;
    fmt::print(stderr, "volshadow-bench: device {}\n", info.run.device);
    const auto log = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
    for (size_t i = 0; i < toRun.size(); ++i) {
        info.run.loadAtStart = loadAverage();
        SweepResult result =
            sweepScene(context, scenes[i], toRun[i].name, plans[i], info.config, log);
        result.notes = notes[i];
        info.run.loadAtEnd = loadAverage();
        const std::filesystem::path base = std::filesystem::path(o.out) / toRun[i].name;
        writeTextFileAtomically(base.string() + ".csv", sweepCsv(result));
        writeTextFileAtomically(base.string() + ".json", sweepJson(info, result));
        fmt::print("{}: {} points in {:.0f} s: {}.csv, {}.json\n", toRun[i].name,
                   result.rows.size(), result.seconds, base.string(), base.string());
    }
    return kExitOk;
}

}  // namespace

SweepCommand addSweepCommand(CLI::App& app) {
    auto o = std::make_shared<SweepOptions>();
    CLI::App* command = app.add_subcommand(
        "sweep",
        "error against time over every knob: per scene, the error of each point against the "
        "CPU reference (scatter AOV at --error-size, on the point's own shadow map and with "
        "exact visibility) and its GPU ms per frame (--size, median of --frames after a "
        "warm-up), for min-max (slices, columns, SVD terms, SVD grid, epipole angle, shadow "
        "map), the ray march (steps, shadow map, path) and incremental integration (slices, "
        "columns, terms): each knob alone around the defaults, then a coarse joint grid, then "
        "the --quality presets. Writes OUT/SCENE.csv and OUT/SCENE.json; tools/plots/pareto.py "
        "draws the fronts (docs/accuracy-vs-time.md). The default lists take about half an "
        "hour on the five shipped scenes on lavapipe with 2 cores.");
    command->add_option("scenes", o->scenes,
                        "shipped scene names (colonnade, ...) or glTF files; default: the five "
                        "shipped scenes");
    command->add_option("--scenes-dir", o->scenesDir, "folder of the shipped scenes")
        ->capture_default_str();
    command->add_option("--out", o->out, "folder of the CSV and JSON files")->capture_default_str();
    command->add_option("--error-size", o->errorSize, "WIDTHxHEIGHT of the error images")
        ->capture_default_str();
    command->add_option("--size", o->size, "WIDTHxHEIGHT of the timed frames")
        ->capture_default_str();
    command->add_option("--frames", o->frames, "timed frames after the warm-up (median)")
        ->capture_default_str();
    command->add_option("--threads", o->threads, "CPU threads of incremental integration")
        ->capture_default_str();
    std::string knobHelp =
        "replace a knob list, NAME=V1,V2,... (repeatable); the lists and their defaults:";
    for (const auto& [name, values] : describeKnobs(defaultKnobs(false))) {
        knobHelp += fmt::format("\n  {}={}", name, values);
    }
    // One list per --knob: a scene after it is not taken for another list.
    command->add_option("--knob", o->knobs, knobHelp)->allow_extra_args(false);
    command->add_flag("--dense", o->dense,
                      "denser default lists (about three times the points: hours, not minutes)");
    command->add_flag("--no-grid", o->noGrid, "each knob alone only, no joint grid");
    command->add_flag("--no-presets", o->noPresets, "leave out the --quality presets' points");
    command->add_flag("--presets-only", o->presetsOnly,
                      "only the --quality presets' points (what docs/accuracy-vs-time.md's "
                      "preset table quotes)");
    command->add_option("--methods", o->methods, "minmax, raymarch, incremental (default all)")
        ->delimiter(',')
        ->allow_extra_args(false);
    command
        ->add_option("--light", o->light,
                     "the light added to a glTF file without one: point, spot, directional")
        ->capture_default_str();
    command->add_flag("--list", o->list, "print every scene's points and exit, measuring nothing");
    command->add_option("--device", o->device,
                        "Vulkan device by index or name substring (default lavapipe)");
    return {command, [o](const std::string& commandLine) { return runSweep(*o, commandLine); }};
}

}  // namespace vs::bench
