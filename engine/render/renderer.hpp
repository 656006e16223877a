#pragma once
// Renders a scene: builds the frame graph of the passes the scene needs (shadow map, camera,
// scattering, composite), runs it on the device and reads the requested AOV back.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "image/float_image.hpp"
#include "minmax/incremental_integration.hpp"
#include "render/render_settings.hpp"
#include "scene/scene.hpp"
#include "vk/gpu_timer.hpp"

namespace vs::vk {
class Context;
}

namespace vs::render {

/// Progress of a long CPU computation: (done, total).
using ProgressFn = std::function<void(size_t, size_t)>;

/// What the min-max method did in a frame.
struct MinmaxReport {
    uint32_t terms = 0;        ///< SVD terms (0 for a directional light)
    double residual = 0.0;     ///< largest relative SVD residual of the tables
    size_t pixels = 0;         ///< pixels of the image
    size_t boundHits = 0;      ///< traversals that reached --max-iterations (finished by a march)
    size_t marchedPixels = 0;  ///< pixels ray-marched near the epipole
    /// Per pixel, row 0 at the top: 1 traversed, 2 traversal hit the bound, 0 ray-marched.
    std::vector<uint8_t> status;
};

/// An image of the graph read back whole: texel (x, y) of layer l at
/// ((l * height + y) * width + x) * channels, row 0 as the GPU stores it (not flipped).
struct ReadBackImage {
    uint32_t width = 0, height = 0, layers = 0, channels = 0;
    std::vector<float> texels;
};

struct FrameResult {
    FloatImage image;  ///< the requested AOV, channels R,G,B
    /// With RenderSettings::display on the final AOV: sRGB codes, RGB, row 0 at the top.
    std::vector<uint8_t> display;
    std::vector<vk::PassTime> passes;  ///< GPU time per pass of the last timed frame
    std::string graphText;             ///< the compiled graph that ran
    /// CPU ms before the GPU work: deciding the frame's effects, preparing the min-max state
    /// (tables included) and building and compiling the graph.
    double setupMs = 0.0;
    std::optional<MinmaxReport> minmax;  ///< with --method minmax and a medium
    /// With --method reference: the integrator's error bound over the image, relative to
    /// the in-scattered radiance (sum of per-pixel bounds / sum of scatter).
    std::optional<double> referenceErrorEstimate;
    /// With --method incremental: what the CPU method did; its wall ms (readback excluded)
    /// are the median of the timed runs when timed (Renderer::render).
    std::optional<minmax::IncrementalStats> incremental;
    /// With RenderSettings::readIntermediates: by name, "shadow-map", "rectified" (level 0 of
    /// the tree atlas), "tree", "rectified-T", "prefix" (as far as the frame has them).
    std::map<std::string, ReadBackImage> intermediates;
};

class Renderer {
public:
    Renderer(vk::Context& context, const scene::Scene& scene);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Renders one frame. `timedFrames` > 0 runs a warm-up frame first, then that many
    /// frames, and reports the per-pass median (the CPU part of --method incremental too).
    FrameResult render(const RenderSettings& settings, uint32_t timedFrames = 0,
                       const ProgressFn& progress = {});

    /// The compiled graph `render` would run, as text or Graphviz DOT.
    std::string describeGraph(const RenderSettings& settings, bool dot);

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace vs::render
