#pragma once
// What one `volshadow render` frame computes, and how.

#include <cstdint>
#include <map>
#include <string>

#include "fg/frame_graph.hpp"
#include "minmax/minmax_settings.hpp"
#include "passes/geometry_settings.hpp"
#include "passes/minmax/minmax_forms.hpp"

namespace vs::render {

enum class Method { Raymarch, Reference, Minmax, Incremental };
enum class Aov { Final, Scatter, Transmittance };

const char* toString(Method method);
const char* toString(Aov aov);
/// The methods whose in-scattering the CPU computes from the read-back shadow map and camera
/// distances (reference, incremental); the others render it on the GPU.
bool runsOnCpu(Method method);
/// std::thread::hardware_concurrency, at least 1: the default of RenderSettings::threads.
uint32_t defaultCpuThreads();

struct RenderSettings {
    uint32_t width = 512;
    uint32_t height = 384;
    Method method = Method::Raymarch;
    uint32_t steps = 256;        ///< ray-march steps per ray
    uint32_t shadowSize = 1024;  ///< side of the shadow map (each cube face for a point light)
    fg::PassForm path = fg::PassForm::Fragment;  ///< form of every scattering pass
    /// Overrides `path` for single passes, by name ("--pass-form NAME=FORM"): "raymarch", or
    /// a min-max pass of passes::kMinmaxPassNames (rectify, tree, prefix, scatter, epipole,
    /// unshadowed).
    std::map<std::string, fg::PassForm> passForms;
    /// How timed frames time their passes (fg::PassClock): GPU timestamps, or each pass
    /// submitted alone on the wall clock ("--pass-clock wall"; the bench's choice on lavapipe).
    fg::PassClock passClock = fg::PassClock::Gpu;
    Aov aov = Aov::Final;
    double referenceTolerance = 1e-4;  ///< relative tolerance of the CPU reference per ray
    /// The CPU reference's visibility and ray ends: the GPU's shadow map and surface
    /// distances (false), or exact ray-triangle geometry (true, "--reference-visibility exact").
    bool referenceExact = false;
    /// Also tone-map the final AOV on the GPU (the tonemap pass) into display codes.
    bool display = false;
    float exposure = 1.0f;                   ///< of the tone curve (engine/image/tonemap.hpp)
    minmax::MinmaxSettings minmax;           ///< --method minmax and incremental
    uint32_t threads = defaultCpuThreads();  ///< --method incremental: CPU threads
    /// The GPU methods build only the passes of the effects the frame has
    /// (effect/effect_detection.hpp); false ("--no-effect-culling"): every pass the scene's
    /// geometry, light and medium could need, the graph to compare the culled one with.
    bool cullEffects = true;
    /// Tests: with --method minmax, also read back the shadow map and the min-max
    /// intermediates (FrameResult::intermediates), to compare the forms and the CPU twin.
    bool readIntermediates = false;
    /// How the shadow-map and camera passes draw the scene ("--draw-batching",
    /// "--depth-prepass").
    passes::GeometrySettings geometry;
    /// Benchmarks ("--depth-only-passes"): also run bare depth-only passes of the scene's
    /// geometry from the camera ("depth-only camera") and from the light ("depth-only light"),
    /// kept though nothing reads them, to measure the geometry passes against.
    bool depthOnlyPasses = false;
};

/// The form of the ray march and of each min-max pass: `path`, overridden by `passForms`.
fg::PassForm raymarchForm(const RenderSettings& settings);
passes::MinmaxForms minmaxForms(const RenderSettings& settings);

/// Checks ranges; throws vs::Error naming the field ("steps", "minmax.slices").
void validateSettings(const RenderSettings& settings);

}  // namespace vs::render
