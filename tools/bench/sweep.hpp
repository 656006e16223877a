#pragma once
// `volshadow-bench sweep`: every point of a sweep plan (sweep_plan.hpp) on one scene, its error
// against the CPU reference and its time, measured as measureScene (bench.hpp) measures the
// defaults: error on the scatter AOV at the error size against the reference on the same
// shadow map (and against the reference with exact visibility), time per pass at the timing
// size after a warm-up frame, the median of the timed frames.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "bench.hpp"
#include "scene/scene.hpp"
#include "sweep_plan.hpp"

namespace vs::bench {

struct SweepConfig {
    Size errorSize{128, 128};
    Size timingSize{512, 512};
    /// Timed frames after the warm-up. Fewer than measureScene's 5: a sweep times a hundred
    /// points a scene, and lavapipe's 2 cores make a 2048-step frame several seconds.
    uint32_t frames = 3;
    uint32_t cpuThreads = render::defaultCpuThreads();
};

struct SweepRow {
    SweepPoint point;
    /// Relative L1 of the scatter AOV at the error size against the CPU reference on the same
    /// shadow map (the method's integration error), and against the reference with exact
    /// ray-triangle visibility and ray ends (the shadow map's resolution counted too).
    double errorSameMap = 0.0;
    double errorExact = 0.0;
    /// At the timing size. GPU methods: the GPU ms of the frame and of its scattering passes.
    /// Incremental integration: scatter is its CPU wall ms (readback excluded), and frame adds
    /// the GPU ms of the shadow map and camera passes it runs before.
    double frameMs = 0.0;
    double scatterMs = 0.0;
    double cpuMs = 0.0;           ///< incremental: CPU ms over all threads
    MethodTiming gpu;             ///< the GPU passes of the timed frame
    render::MinmaxReport minmax;  ///< min-max at the timing size (terms, marched pixels)
    uint32_t svdTerms = 0;        ///< the terms the tables used (min-max, incremental)
    double seconds = 0.0;         ///< wall time of the point, error and timing
};

struct SweepResult {
    std::string name;                ///< file stem
    std::string light;               ///< light type
    std::vector<std::string> notes;  ///< what was added to the scene (a light, a fog)
    SceneTraits traits;
    std::vector<SweepRow> rows;
    /// Points the renderer refused on this scene, with its message (a coloured spot light's
    /// per-row tables cannot hold 2048 slices x 4 terms in a DX9-class texture, for one).
    std::vector<std::pair<SweepPoint, std::string>> refused;
    std::map<uint32_t, double> referenceSeconds;  ///< per shadow size, the same-map reference
    double exactReferenceSeconds = 0.0;
    double seconds = 0.0;  ///< the whole scene
};

/// The traits of a scene for the planner.
SceneTraits traitsOf(const scene::Scene& scene);

/// Measures every point on `scene`. Throws vs::Error when a render fails or the reference is
/// black.
SweepResult sweepScene(vk::Context& context, const scene::Scene& scene, const std::string& name,
                       const std::vector<SweepPoint>& points, const SweepConfig& config,
                       const LogFn& log);

}  // namespace vs::bench
