#pragma once
// The 1D min-max mipmap method as frame-graph passes, each logical pass in a fragment form
// (the DX9 profile) or a compute form (minmax_forms.hpp), one file each:
//   rectify            S[alpha, column] (and the light factor T for spot lights)
//   minmax level k     one level of the per-row min-max tree, k = 1 .. levels-1 (fragment)
//   minmax merge       the odd levels into the texture of the even ones: one tree texture
//   minmax tree        compute form of the two above: every level in one dispatch
//   prefix init, prefix block sums, prefix block step s, prefix within blocks
//                      per-row prefix sums of Gamma_i T (spot lights only), in blocks
//   prefix sums        compute form of the four above: a workgroup scan a row
//   minmax scatter     per pixel: stackless traversal, lit runs from the tables
//   epipole march      ray marching of the pixels near the epipole (only when some exist)
//   minmax unshadowed scatter  instead of all the above but a spot light's rectify and
//                      prefix passes, when nothing casts a shadow into the visible volume
//   upload svd tables  a copy of the tables into the slot's images, when they changed
// The CPU part of a frame (epipolar setup, SVD tables) is engine/minmax, driven per slot by
// MinmaxState (minmax_state.hpp); each pass mirrors its CPU emulation there. See
// engine/passes/minmax/README.md.

#include "fg/frame_graph.hpp"
#include "passes/minmax/minmax_forms.hpp"
#include "passes/minmax/minmax_state.hpp"
#include "passes/pass_resources.hpp"

namespace vs::passes {

/// The images between the passes, for tests that read them back (MinmaxInputs::intermediates).
struct MinmaxIntermediates {
    fg::ImageHandle rectified;  ///< "minmax-tree" as rectify left it: level 0 (S) only
    fg::ImageHandle tree;       ///< "minmax-tree" with every level (the walk's input)
    fg::ImageHandle t;          ///< "rectified-T" (spot lights)
    fg::ImageHandle prefix;     ///< a spot light's per-row sums (the last prefix pass's)
};

struct MinmaxInputs {
    uint32_t width = 0;
    uint32_t height = 0;
    fg::ImageHandle surfaceDistance;
    fg::ImageHandle shadowMap;  ///< invalid without geometry
    /// Nothing casts a shadow into the visible volume (effect/effect_detection.hpp): each ray
    /// is lit over its whole length, one pass ("minmax unshadowed scatter") instead of the
    /// rectified map, the tree and the walk. Needs resources.shadowed false.
    bool unshadowed = false;
    /// Adds the epipole march even when no pixel is marched: the graph without effect
    /// culling, for comparison (RenderSettings::cullEffects).
    bool alwaysEpipolePass = false;
    /// The form of each logical pass.
    MinmaxForms forms = MinmaxForms::all(fg::PassForm::Fragment);
    /// Receives the intermediates' handles when not null.
    MinmaxIntermediates* intermediates = nullptr;
};

/// Radix of the prefix-sum log steps: each pass reads this many texels and multiplies the
/// reach by it (2 is Hillis-Steele). They scan the table of block totals (kPrefixBlock).
inline constexpr uint32_t kPrefixRadix = 8;

/// The fragment form sums a row's terms in blocks of this many texels: the blocks' totals
/// (a table kPrefixBlock times narrower) are scanned by log steps, and each texel adds the
/// terms of its own block. A texel reads (j mod B) + 2 texels, and two passes write the whole
/// table, where radix-8 log steps over the whole table read 8 a pass in four passes.
inline constexpr uint32_t kPrefixBlock = 8;

/// A spot light without a projector texture keeps its per-row sums every 4th column edge:
/// T is then its falloff alone, smooth over tens of columns, so P interpolates linearly
/// between those edges, and the prefix passes write a quarter of the texels. A projector
/// texture has detail at the column scale: stride 1.
inline constexpr uint32_t kFalloffStride = 4;

/// Adds the passes; returns the in-scattered radiance (RGBA32F; alpha 1 traversed, 2 the
/// traversal hit its bound, 0 ray-marched near the epipole).
fg::ImageHandle addMinmaxPasses(fg::FrameGraph& graph, const PassResources& resources,
                                const MinmaxState& minmax, const MinmaxInputs& inputs,
                                fg::ImageHandle target = {});

}  // namespace vs::passes
