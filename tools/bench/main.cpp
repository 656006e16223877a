// volshadow-bench: min-max against ray marching at equal error on every shipped scene, on one
// device in one run (docs/results.md, "Min-max against ray marching at equal error"); and
// `volshadow-bench sweep`, error against time over every knob (docs/accuracy-vs-time.md).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "bench.hpp"
#include "cli_support.hpp"
#include "core/atomic_write.hpp"
#include "core/error.hpp"
#include "minmax/incremental_integration.hpp"
#include "render/render_settings.hpp"
#include "report.hpp"
#include "sweep_command.hpp"
#include "vk/context.hpp"

namespace {

using vs::bench::kExitError;
using vs::bench::kExitOk;
using vs::bench::kExitUsage;

struct Options {
    std::string scenes = VOLSHADOW_SCENES_DIR;
    std::string errorSize = "128x128";
    std::string size = "512x512";
    uint32_t shadowSize = 1024;
    uint32_t frames = 5;
    uint32_t rounds = 3;
    uint32_t threads = vs::render::defaultCpuThreads();
    std::vector<std::string> only;
    std::vector<std::string> forms{"fragment", "compute"};
    std::string passClock{vs::fg::toString(vs::fg::PassClock::Wall)};
    std::string json;
    std::string device;
};

/// The scenes to run, shipped order kept; --only takes "colonnade" or "colonnade.gltf".
std::vector<std::string> selectScenes(const std::vector<std::string>& only) {
    std::vector<std::string> wanted;
    for (std::string name : only) {
        if (name.ends_with(".gltf")) {
            name.resize(name.size() - 5);
        }
        if (!vs::bench::isShippedScene(name)) {
            vs::fail("--only {}: not a shipped scene ({})", name, vs::bench::shippedSceneList());
        }
        wanted.push_back(name);
    }
    std::vector<std::string> scenes;
    for (const char* name : vs::bench::kShippedScenes) {
        if (wanted.empty() || std::find(wanted.begin(), wanted.end(), name) != wanted.end()) {
            scenes.emplace_back(name);
        }
    }
    return scenes;
}

int run(const Options& o, const std::string& command) {
    if (!o.json.empty() && std::filesystem::path(o.json).extension() != ".json") {
        vs::fail("--json {}: the file must end in .json", o.json);
    }
    if (o.frames == 0) {
        vs::fail("--frames 0: must be at least 1");
    }
    vs::bench::RunInfo info;
    info.command = command;
    info.loadAtStart = vs::bench::loadAverage();
    info.cpus = std::thread::hardware_concurrency();
    info.config.errorSize = vs::bench::parseSize(o.errorSize, "--error-size");
    info.config.timingSize = vs::bench::parseSize(o.size, "--size");
    info.config.shadowSize = o.shadowSize;
    info.config.frames = o.frames;
    if (o.rounds == 0) {
        vs::fail("--rounds 0: must be at least 1");
    }
    info.config.rounds = o.rounds;
    if (o.threads == 0 || o.threads > vs::minmax::kMaxCpuThreads) {
        vs::fail("--threads {}: must be between 1 and {}", o.threads, vs::minmax::kMaxCpuThreads);
    }
    info.config.cpuThreads = o.threads;
    info.config.passClock = *vs::fg::passClockNamed(o.passClock);  // checked by the option
    info.config.forms.clear();
    for (const std::string& form : o.forms) {
        const vs::fg::PassForm parsed =
            form == "compute" ? vs::fg::PassForm::Compute : vs::fg::PassForm::Fragment;
        if (std::find(info.config.forms.begin(), info.config.forms.end(), parsed) !=
            info.config.forms.end()) {
            vs::fail("--form {}: given twice", form);
        }
        info.config.forms.push_back(parsed);
    }
    const std::vector<std::string> names = selectScenes(o.only);
    std::vector<std::filesystem::path> files;
    for (const std::string& name : names) {
        files.push_back(std::filesystem::path(o.scenes) / (name + ".gltf"));
        if (!std::filesystem::is_regular_file(files.back())) {
            vs::fail("--scenes {}: {} is missing", o.scenes, files.back().string());
        }
    }

    // No validation: the layer's checks run inside every command and perturb the timings.
    vs::vk::Context context(vs::vk::ContextOptions{.validate = false, .device = o.device});
    if (context.validationEnabled()) {
        fmt::print(stderr,
                   "volshadow-bench: warning: validation is on (VOLSHADOW_VALIDATE): "
                   "the timings include its overhead\n");
    }
    info.device = context.properties().deviceName;
    fmt::print(stderr, "volshadow-bench: device {}\n", info.device);

    std::vector<vs::bench::SceneResult> results;
    results.reserve(files.size());
    const auto log = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
    for (const std::filesystem::path& file : files) {
        results.push_back(vs::bench::measureScene(context, file, info.config, log));
    }
    info.loadAtEnd = vs::bench::loadAverage();
    fmt::print("{}", vs::bench::markdownReport(info, results));
    if (!o.json.empty()) {
        vs::writeTextFileAtomically(o.json, vs::bench::jsonReport(info, results));
    }
    return kExitOk;
}

int parseAndRun(int argc, char** argv) {
    Options o;
    CLI::App app{
        "volshadow-bench: the 1D min-max method against ray marching at equal error. Per "
        "shipped scene: the error of --method minmax against the CPU reference (scatter AOV, "
        "same shadow map), the fewest ray-march steps reaching it (doubling from 8 to 16384, "
        "then bisection), and the GPU time of both per pass, min-max in each --form side by side; "
        "beside them the error and CPU time "
        "of --method incremental. Prints a markdown report.\n"
        "Exit codes: 0 success; 1 bad input or a rendering failure; 2 malformed command line."};
    app.add_option("--scenes", o.scenes, "folder of the shipped scenes")->capture_default_str();
    app.add_option("--error-size", o.errorSize,
                   "WIDTHxHEIGHT of the error images; the CPU reference's time grows with the "
                   "pixels (2-7 s per scene at 128x128 on 2 cores)")
        ->capture_default_str();
    app.add_option("--size", o.size, "WIDTHxHEIGHT of the timed frames")->capture_default_str();
    app.add_option("--shadow-size", o.shadowSize,
                   "shadow map side (each cube face for a point light), errors and timings")
        ->capture_default_str();
    app.add_option("--frames", o.frames, "timed frames after the warm-up; the median is reported")
        ->capture_default_str();
    app.add_option("--rounds", o.rounds,
                   "rounds of the min-max forms' timed frames, the forms alternating; each "
                   "pass's median over the rounds")
        ->capture_default_str();
    app.add_option("--threads", o.threads, "CPU threads of incremental integration")
        ->capture_default_str();
    app.add_option("--form", o.forms,
                   "min-max form to measure, every pass in it (--path; repeatable, in this "
                   "order); each form's error, time and ratio to the ray march")
        ->check(CLI::IsMember({"fragment", "compute"}))
        ->capture_default_str();
    app.add_option("--pass-clock", o.passClock,
                   "wall: each pass submitted alone, timed by the CPU clock until the queue "
                   "is idle (lavapipe's timestamps miss most of a masked fragment pass); gpu: "
                   "timestamps around each pass in one submission")
        ->check(CLI::IsMember(vs::fg::passClockNames()))
        ->capture_default_str();
    app.add_option("--only", o.only, "run only this scene (repeatable), e.g. --only colonnade");
    app.add_option("--json", o.json,
                   "also write the results, every step-search trial included, "
                   "to this .json file");
    app.add_option("--device", o.device,
                   "Vulkan device by index or name substring (default lavapipe; also "
                   "VOLSHADOW_DEVICE)");
    const vs::bench::SweepCommand sweep = vs::bench::addSweepCommand(app);
    app.require_subcommand(0, 1);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kExitOk : kExitUsage;
    }
    const std::string command = vs::bench::commandLine(argc, argv);
    if (sweep.command->parsed()) {
        return sweep.run(command);
    }
    return run(o, command);
}

}  // namespace

int main(int argc, char** argv) {
    // Everything, the command-line setup included, inside the handlers: no exception leaves
    // main, so a failure always ends with a message and exit code 1.
    try {
        return parseAndRun(argc, argv);
    } catch (const vs::Error& e) {
        std::fprintf(stderr, "volshadow-bench: error: %s\n", e.what());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volshadow-bench: unexpected error: %s\n", e.what());
    } catch (...) {
        std::fprintf(stderr, "volshadow-bench: unexpected error\n");
    }
    return kExitError;
}
