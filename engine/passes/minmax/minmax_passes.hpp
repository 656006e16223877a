#pragma once
// The 1D min-max mipmap method as frame-graph passes, fragment form only (the DX9 profile):
//   rectify            S[alpha, column] (and the light factor T for spot lights)
//   minmax level k     one level of the per-row min-max tree, k = 1 .. levels-1
//   minmax merge       the odd levels into the texture of the even ones: one tree texture
//   prefix init/step   per-row prefix sums of Gamma_i T (spot lights only), log-step passes
//   minmax scatter     per pixel: stackless traversal, lit runs from the tables
//   epipole march      ray marching of the pixels near the epipole (only when some exist)
// The CPU part of a frame (epipolar setup, SVD tables) is engine/minmax; each pass mirrors
// its CPU emulation there. See engine/passes/minmax/README.md.

#include <memory>
#include <optional>

#include "fg/frame_graph.hpp"
#include "minmax/epipolar_setup.hpp"
#include "minmax/minmax_settings.hpp"
#include "minmax/scattering_tables.hpp"
#include "passes/minmax/gpu_tables.hpp"
#include "passes/minmax/minmax_uniforms.hpp"
#include "passes/minmax/tree_atlas.hpp"
#include "passes/pass_resources.hpp"
#include "vk/buffer.hpp"
#include "vk/image.hpp"

namespace vs::passes {

/// What the CPU computed for this frame, and the tables it uploaded.
struct MinmaxFrameState {
    minmax::EpipolarSetup setup;
    std::optional<minmax::ScatteringTables> tables;  ///< point and spot lights
    MinmaxUniforms uniforms{};
    bool textured = false;               ///< spot light: per-row prefix sums of Gamma_i T
    uint32_t prefixStride = 1;           ///< columns a texel of the per-row sums (kFalloffStride)
    bool epipolePass = false;            ///< some pixel is ray-marched instead of traversed
    TreeAtlas atlas;                     ///< where S and each tree level sit
    std::optional<GpuTables> gpuTables;  ///< the tables as uploaded (four terms a texel)
    std::unique_ptr<vk::Buffer> uniformBuffer;
    std::unique_ptr<vk::Image> bTable, pTable, gammaColumn;
};

/// The CPU share of a frame: the epipolar setup, the SVD tables and their upload, the
/// uniforms. Throws vs::Error for settings out of range (naming the flag).
std::unique_ptr<MinmaxFrameState> prepareMinmax(vk::Context& context, const scene::Scene& scene,
                                                uint32_t width, uint32_t height,
                                                const minmax::MinmaxSettings& settings);

struct MinmaxInputs {
    uint32_t width = 0;
    uint32_t height = 0;
    fg::ImageHandle surfaceDistance;
    fg::ImageHandle shadowMap;  ///< invalid without geometry
};

/// Radix of the prefix-sum passes: each pass reads this many texels and multiplies the reach
/// by it (2 is Hillis-Steele). 1024 columns take 4 passes at 8 instead of 10 at 2.
inline constexpr uint32_t kPrefixRadix = 8;

/// A spot light without a projector texture keeps its per-row sums every 4th column edge:
/// T is then its falloff alone, smooth over tens of columns, so P interpolates linearly
/// between those edges, and the prefix passes write a quarter of the texels. A projector
/// texture has detail at the column scale: stride 1.
inline constexpr uint32_t kFalloffStride = 4;

/// Adds the passes; returns the in-scattered radiance (RGBA32F; alpha 1 traversed, 2 the
/// traversal hit its bound, 0 ray-marched near the epipole).
fg::ImageHandle addMinmaxPasses(fg::FrameGraph& graph, const PassResources& resources,
                                const MinmaxFrameState& state, const MinmaxInputs& inputs,
                                fg::ImageHandle target = {});

}  // namespace vs::passes
