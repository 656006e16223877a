#pragma once
// Min-max against ray marching at equal error, one scene at a time: the error of each method
// against the CPU reference, the fewest ray-march steps that reach min-max's error, and the GPU
// time of both at the timing resolution; beside them incremental integration's error and CPU
// time.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "image/float_image.hpp"
#include "render/renderer.hpp"
#include "vk/gpu_timer.hpp"

namespace vs::vk {
class Context;
}

namespace vs::bench {

struct Size {
    uint32_t width = 0;
    uint32_t height = 0;
};

struct BenchConfig {
    /// Error images are small because the CPU reference dominates their cost: on 2 cores with
    /// lavapipe it took 2-7 s per scene at 128x128 (idle to busy machine) and 11-15 s at
    /// 256x256, so 512x512 would be about a minute per scene. The step counts found at 128x128
    /// and 256x256 agree (docs/results.md).
    Size errorSize{128, 128};
    Size timingSize{512, 512};
    /// One map for everything: the reference reads the GPU's map, so the error measures the
    /// integration alone, and the timed frames use the map the error was measured with.
    uint32_t shadowSize = 1024;
    uint32_t frames = 5;  ///< timed frames after the warm-up; the median is reported
    /// Rounds of the min-max forms' timed frames, the forms alternating in each, so that a
    /// change of the machine's load falls on both; each pass's median over the rounds.
    uint32_t rounds = 3;
    /// CPU threads of --method incremental.
    uint32_t cpuThreads = render::defaultCpuThreads();
    uint32_t minSteps = 8;
    uint32_t maxSteps = 16384;
    /// The forms min-max runs in, each on every pass (`--path`), measured side by side in one
    /// run: their errors and times, each form's ratio to the ray march (docs/results.md).
    std::vector<fg::PassForm> forms{fg::PassForm::Fragment, fg::PassForm::Compute};
    /// How the timed frames time their passes: each pass submitted alone on the wall clock
    /// by default, since lavapipe's timestamps miss most of a fragment pass that a depth test
    /// thins out (an epipole march of 350 ms read 11 ms); `--pass-clock gpu` for timestamps.
    fg::PassClock passClock = fg::PassClock::Wall;
};

/// One ray-march evaluation of the step search.
struct StepsTrial {
    uint32_t steps = 0;
    double error = 0.0;
};

struct MethodTiming {
    std::vector<vk::PassTime> passes;  ///< median per pass over the timed frames
    double scatterMs = 0.0;            ///< the volumetric passes only (isScatterPass)
    double frameMs = 0.0;              ///< every pass of the frame
};

/// Min-max in one form (every pass in it): its error at the error size and its time.
struct FormResult {
    fg::PassForm form = fg::PassForm::Fragment;
    double error = 0.0;
    MethodTiming timing;
    /// What min-max did (terms, bound hits, marched pixels) in the error and the timed frames.
    render::MinmaxReport atErrorSize;
    render::MinmaxReport atTimingSize;
};

struct SceneResult {
    std::string name;   ///< file stem, e.g. "colonnade"
    std::string light;  ///< light type, e.g. "spot"
    /// One per BenchConfig::forms, in that order.
    std::vector<FormResult> minmax;
    /// The step search's target: the smallest of the forms' errors (they agree to ~1e-7, so
    /// the forms share one step count, as accurate as each of them).
    double minmaxError = 0.0;
    /// Fewest steps whose error is <= minmaxError; maxSteps when `reached` is false.
    uint32_t raymarchSteps = 0;
    bool reached = false;  ///< some step count up to maxSteps reached minmax's error
    bool atFloor = false;  ///< minSteps already did: fewer steps were not tried
    double raymarchError = 0.0;
    std::vector<StepsTrial> trials;  ///< in the order they ran
    MethodTiming raymarch;
    /// Incremental integration (CPU, same settings as min-max): its error at the error size,
    /// and what it did at the timing size, its times the medians over the timed runs.
    double incrementalError = 0.0;
    minmax::IncrementalStats incremental;
    double referenceSeconds = 0.0;  ///< wall time of the CPU reference, for planning runs
    double searchSeconds = 0.0;     ///< wall time of the step search
};

/// The passes counted as the scattering part: min-max's rectify .. epipole march (levels and
/// prefix sums included) and the ray march. Shadow map, camera and composite are not.
bool isScatterPass(const std::string& name);

/// Wall seconds since `start`, for the progress lines and for planning runs.
double secondsSince(std::chrono::steady_clock::time_point start);

/// The frame and scattering ms of a frame's per-pass times (the passes kept).
MethodTiming summarise(std::vector<vk::PassTime> passes);

/// Each pass's median over `rounds`, every pass any round ran (0 ms in a round without it:
/// the tables' upload runs in the first only).
std::vector<vk::PassTime> medianOverRounds(const std::vector<std::vector<vk::PassTime>>& rounds);

/// Relative L1 of `image` against `reference`; a NaN or infinity anywhere makes it +inf, which
/// no error target accepts.
double relativeError(const FloatImage& image, const FloatImage& reference);

/// Progress lines for a person watching a run of several minutes.
using LogFn = std::function<void(const std::string&)>;

/// Measures one scene. Throws vs::Error when a render fails.
SceneResult measureScene(vk::Context& context, const std::filesystem::path& file,
                         const BenchConfig& config, const LogFn& log);

}  // namespace vs::bench
