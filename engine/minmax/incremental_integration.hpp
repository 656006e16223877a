#pragma once
// Incremental integration (Baran, Chen, Ragan-Kelley, Durand, Lehtinen, "A Hierarchical
// Volumetric Shadow Algorithm for Single Scattering", SIGGRAPH Asia 2010) on the CPU, on the
// min-max method's rectified map S and SVD tables (README.md, "Incremental integration").
//
// Per slice (row alpha of S), the camera rays that read the row are taken in increasing beta.
// Column j is lit for the ray at beta iff S[j] > beta (algorithm.md 4), so as beta grows
// columns only turn from lit to shadowed: each becomes shadowed once, when beta passes S[j]
// (an event list of the row's columns sorted by S). Point and spot lights keep, per SVD term
// i and channel, a partial-sum tree over the still-lit columns of Gamma_i integrated over the
// column (times the light factor T of the row for a spot light, as its per-row prefix sums
// are); a ray's in-scattering is
//   (1 / (D sin beta)) sum_i B_i(beta) (tree prefix over [0, c_end) + partial column),
// the last column partial as traverseRow does it (lit over [c_end, x_end] iff S[c_last] >
// beta). A directional light's per-column integral depends on beta (exp(-sigma_t h / sin
// beta)): its rows keep the maximal lit runs instead, and a ray sums the closed form of
// directional.hpp over the runs below its end. Near-epipole pixels (rayMarched) take the
// fallback of the CPU emulation (fallback_march.hpp).
//
// Exact per column: a traversed pixel sums the lit columns that the min-max traversal sums,
// with the same partial last column, so the two differ by float rounding alone, except where
// the traversal hits maxIterations and marches the rest in steps of several columns.
// Sequential along a slice; slices (and the fallback pixels) are shared among threads, and
// each pixel's value is computed by one task whatever the thread count, so the image does not
// depend on it.

#include <cstddef>
#include <cstdint>

#include "image/float_image.hpp"
#include "minmax/minmax_settings.hpp"
#include "minmax/rectify_cpu.hpp"
#include "reference/surface_distance.hpp"
#include "scene/scene.hpp"

namespace vs::minmax {

/// Most threads renderIncrementalCpu accepts (`--threads`).
inline constexpr uint32_t kMaxCpuThreads = 256;

struct IncrementalStats {
    size_t pixels = 0;         ///< pixels of the image
    size_t marchedPixels = 0;  ///< integrated by the near-epipole fallback (rayMarched)
    size_t slices = 0;         ///< rows of S read by at least one traversed ray
    size_t columns = 0;        ///< columns put in the slices' trees (rectified), summed
    size_t removals = 0;       ///< columns that turned shadowed, summed over the slices
    uint32_t terms = 0;        ///< SVD terms (0 for a directional light)
    double residual = 0.0;     ///< the tables' largest relative SVD residual
    uint32_t threads = 0;      ///< as asked
    double setupMs = 0.0;      ///< wall ms of the epipolar setup and the SVD tables
    double totalMs = 0.0;      ///< wall ms of the whole method, setup included
    /// CPU ms of the process during the method, every thread summed: on a machine shared with
    /// other work the wall time grows with the load, this much less (an idle machine gives
    /// totalMs of about cpuMs / threads).
    double cpuMs = 0.0;
    /// Of cpuMs, the near-epipole fallback's (the reference integrator on marchedPixels).
    double fallbackCpuMs = 0.0;
};

struct IncrementalImages {
    FloatImage scatter;        ///< R, G, B in-scattered radiance
    FloatImage transmittance;  ///< R, G, B exp(-sigma_t d) of each pixel's ray
};

/// Renders the scatter and transmittance images on `threads` threads (1..kMaxCpuThreads).
/// Rays end where `distances` says, else at the far plane (as renderMinmaxCpu). Throws
/// vs::Error for settings out of range or a shadow map that does not fit the light.
IncrementalImages renderIncrementalCpu(const scene::Scene& scene, uint32_t width, uint32_t height,
                                       const reference::SurfaceDistance& distances,
                                       const ShadowMapView& shadowMap,
                                       const MinmaxSettings& settings, uint32_t threads,
                                       IncrementalStats* stats = nullptr);

}  // namespace vs::minmax
