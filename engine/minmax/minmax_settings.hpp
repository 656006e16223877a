#pragma once
// Settings of the 1D min-max mipmap method (algorithm.md sections 4-9), shared by the CPU
// emulation and the GPU passes. See engine/minmax/README.md for what each one trades.

#include <cstdint>

namespace vs::minmax {

/// Largest texture side the DX9-class fragment path allows (dx9-profile.md).
inline constexpr uint32_t kMaxTextureSide = 4096;
/// Most SVD terms a table keeps (and the most terms == 0 may choose).
inline constexpr uint32_t kMaxTerms = 16;

struct MinmaxSettings {
    /// rows of the rectified map (epipolar slices), 1..4096. 1024: a spot light reads its
    /// light factor T from the nearest row, and a projector texture needs the rows
    /// (docs/results.md: 512 rows leave 2.8% on the projector scene, 1024 rows 1.4%).
    uint32_t slices = 1024;
    uint32_t columns = 1024;    ///< light-angle columns, 1..4096, any width
    uint32_t terms = 4;         ///< SVD terms N; 0 = the smallest N meeting errorTarget
    double errorTarget = 1e-3;  ///< terms == 0: relative SVD residual to reach (N <= 16)
    /// terms == 0: the most terms the caller's tables can hold (a spot light's per-row sums
    /// on the GPU must fit a 4096-texel height; set by the pass, not a flag).
    uint32_t automaticTermsCap = kMaxTerms;
    /// SVD sampling grid (beta x gamma). 0 = choose from the phase function's |g|
    /// (svdGridForPhase): 64 for |g| <= 0.5, 128 up to 0.8, 256 above.
    uint32_t gridBeta = 0;
    uint32_t gridGamma = 0;
    uint32_t betaTableSize = 256;  ///< samples of each B_i over the frame's beta range
    /// Radians: pixels with beta < epipoleAngle or pi - beta < epipoleAngle are ray-marched.
    double epipoleAngle = 0.02;
    /// Pixels whose ray, if it ran to the far plane, would end before minRaySpan * columnMax
    /// (gamma_end or h_end) are ray-marched too: near the anti-epipole of a point or spot
    /// light the whole ray is squeezed into a sliver of the tables' gamma range, and near a
    /// directional light's epipole it crosses only a few columns (README: "Near the epipole").
    double minRaySpan = 0.0625;
    /// Point and spot lights: pixels whose far-plane end lies within tailCells SVD grid cells
    /// (in gamma) of pi - beta are ray-marched too. The ray's tail, where the medium's
    /// attenuation acts (s ~ 1 / sigma_t), then sits in gamma within D sin(beta) sigma_t of
    /// pi - beta, inside the grid's last cell, whose linear interpolation runs to the value at
    /// the far plane: the eye next to a spot light lost 9% (README: "Near the epipole").
    /// 0 turns it off.
    double tailCells = 1.0;
    uint32_t maxIterations = 1024;  ///< traversal steps per pixel before the fallback march
    uint32_t fallbackSteps = 64;    ///< steps of the march that finishes a bound-hit pixel
};

/// Throws vs::Error naming the command-line flag (or the field, when it has no flag) of the
/// first setting out of range.
void validateMinmaxSettings(const MinmaxSettings& settings);

/// The default SVD grid side for Henyey-Greenstein parameter g (algorithm.md section 5: the
/// phase peak must span several grid cells).
uint32_t svdGridForPhase(double g);

}  // namespace vs::minmax
