// volshadow-bench: min-max against ray marching at equal error on every shipped scene, on one
// device in one run. See docs/results.md, "Min-max against ray marching at equal error".

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "bench.hpp"
#include "core/atomic_write.hpp"
#include "core/error.hpp"
#include "minmax/incremental_integration.hpp"
#include "render/render_settings.hpp"
#include "report.hpp"
#include "vk/context.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitError = 1;
constexpr int kExitUsage = 2;

constexpr std::array<const char*, 5> kShippedScenes = {"colonnade", "window_room", "projector",
                                                       "canopy", "unshadowed"};

struct Options {
    std::string scenes = VOLSHADOW_SCENES_DIR;
    std::string errorSize = "128x128";
    std::string size = "512x512";
    uint32_t shadowSize = 1024;
    uint32_t frames = 5;
    uint32_t threads = vs::render::defaultCpuThreads();
    std::vector<std::string> only;
    std::string json;
    std::string device;
};

uint32_t parseSide(std::string_view text, const std::string& flag, const std::string& whole) {
    uint32_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value == 0) {
        vs::fail("{} {}: expected WIDTHxHEIGHT, e.g. 512x512", flag, whole);
    }
    return value;
}

vs::bench::Size parseSize(const std::string& text, const std::string& flag) {
    const size_t x = text.find('x');
    if (x == std::string::npos) {
        vs::fail("{} {}: expected WIDTHxHEIGHT, e.g. 512x512", flag, text);
    }
    const std::string_view view = text;
    return {parseSide(view.substr(0, x), flag, text), parseSide(view.substr(x + 1), flag, text)};
}

/// The 1-minute load average from /proc/loadavg, or -1 where there is none.
double loadAverage() {
    std::ifstream file("/proc/loadavg");
    double load = -1.0;
    return file >> load ? load : -1.0;
}

std::string commandLine(int argc, char** argv) {
    std::string out;
    for (int i = 0; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool quote = arg.empty() || arg.find_first_of(" \t'\"$") != std::string::npos;
        out += (i > 0 ? " " : "") + (quote ? "'" + arg + "'" : arg);
    }
    return out;
}

/// The scenes to run, shipped order kept; --only takes "colonnade" or "colonnade.gltf".
std::vector<std::string> selectScenes(const std::vector<std::string>& only) {
    std::vector<std::string> wanted;
    for (std::string name : only) {
        if (name.ends_with(".gltf")) {
            name.resize(name.size() - 5);
        }
        if (std::find(kShippedScenes.begin(), kShippedScenes.end(), name) == kShippedScenes.end()) {
            vs::fail(
                "--only {}: not a shipped scene (colonnade, window_room, projector, canopy, "
                "unshadowed)",
                name);
        }
        wanted.push_back(name);
    }
    std::vector<std::string> scenes;
    for (const char* name : kShippedScenes) {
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
    info.loadAtStart = loadAverage();
    info.cpus = std::thread::hardware_concurrency();
    info.config.errorSize = parseSize(o.errorSize, "--error-size");
    info.config.timingSize = parseSize(o.size, "--size");
    info.config.shadowSize = o.shadowSize;
    info.config.frames = o.frames;
    if (o.threads == 0 || o.threads > vs::minmax::kMaxCpuThreads) {
        vs::fail("--threads {}: must be between 1 and {}", o.threads, vs::minmax::kMaxCpuThreads);
    }
    info.config.cpuThreads = o.threads;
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
    info.loadAtEnd = loadAverage();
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
        "then bisection), and the GPU time of both per pass; beside them the error and CPU time "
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
    app.add_option("--threads", o.threads, "CPU threads of incremental integration")
        ->capture_default_str();
    app.add_option("--only", o.only, "run only this scene (repeatable), e.g. --only colonnade");
    app.add_option("--json", o.json,
                   "also write the results, every step-search trial included, "
                   "to this .json file");
    app.add_option("--device", o.device,
                   "Vulkan device by index or name substring (default lavapipe; also "
                   "VOLSHADOW_DEVICE)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kExitOk : kExitUsage;
    }
    return run(o, commandLine(argc, argv));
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
