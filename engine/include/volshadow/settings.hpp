#pragma once
// How the in-scattering is computed: the method, its form, and every setting of each method.
// engine/minmax/README.md says what each min-max setting trades; docs/results.md measures it.

#include <cstdint>
#include <map>
#include <string>

#include "volshadow/types.hpp"

namespace volshadow {

/// Largest texture side the DX9-class fragment path allows (docs/dx9-profile.md).
inline constexpr uint32_t kMaxTextureSide = 4096;
/// Most columns of the rectified map: the prefix-sum tables need columns + 1 texels.
inline constexpr uint32_t kMaxColumns = kMaxTextureSide - 1;
/// Most SVD terms a table keeps (and the most terms == 0 may choose).
inline constexpr uint32_t kMaxTerms = 16;

/// Settings of the 1D min-max mipmap method (algorithm.md sections 4-9).
struct MinmaxSettings {
    /// Rows of the rectified map (epipolar slices), 1..4096. A spot light reads its light
    /// factor T from the nearest row, and a projector texture needs the rows (docs/results.md).
    uint32_t slices = 1024;
    uint32_t columns = 1024;  ///< light-angle columns, 1..kMaxColumns, any width
    /// Columns for a directional light, 1..kMaxColumns; 0 = `columns`. A directional light's error
    /// falls with its column width (its columns are offsets h, not angles at a light) while its
    /// walk grows only by a level a doubling: the balanced preset gives it 4095
    /// (docs/results.md, "Columns for a directional light").
    uint32_t directionalColumns = 0;
    /// Columns that only rays leaving the scene's bounds reach are this many times wider
    /// than those inside, 1..64; 1 = equal columns over the whole range (engine/minmax/README.md,
    /// "Columns"). The bounds hold every surface, so the columns inside get the shadows.
    double outerColumnRatio = 8.0;
    uint32_t terms = 4;         ///< SVD terms N; 0 = the smallest N meeting errorTarget
    double errorTarget = 1e-3;  ///< terms == 0: relative SVD residual to reach (N <= 16)
    /// terms == 0: at most this many terms, 1..16. The passes lower it further where a spot
    /// light's per-row sums must fit a 4096-texel height. The balanced and high presets set 8:
    /// grey tables of up to 8 terms run the two-lane-group walk, about as fast as 4 terms.
    uint32_t automaticTermsCap = kMaxTerms;
    /// SVD sampling grid (beta x gamma). 0 = chosen from the phase function's |g|: 64 for
    /// |g| <= 0.5, 128 up to 0.8, 256 above.
    uint32_t gridBeta = 0;
    uint32_t gridGamma = 0;
    uint32_t betaTableSize = 256;  ///< samples of each B_i over the frame's beta range
    /// Radians: pixels with beta < epipoleAngle or pi - beta < epipoleAngle are ray-marched.
    double epipoleAngle = 0.02;
    /// Pixels whose ray, run to the far plane, would end before minRaySpan * columnMax
    /// (gamma_end or h_end) are ray-marched too (engine/minmax/README.md, "Near the epipole").
    double minRaySpan = 0.0625;
    /// Point and spot lights: pixels whose far-plane end lies within tailCells SVD grid cells
    /// (in gamma) of pi - beta are ray-marched too, where the grid's last cell cannot follow
    /// the medium's attenuation (engine/minmax/README.md). 0 turns it off.
    double tailCells = 1.0;
    uint32_t maxIterations = 1024;  ///< traversal steps per pixel before the fallback march
    uint32_t fallbackSteps = 64;    ///< steps of the march that finishes a bound-hit pixel
    /// Epipolar sampling, in pixels: the walk runs at samples this far apart along each
    /// slice's line (at the image centre's pixel angle), and a pixel between two samples whose
    /// ray lengths match its own takes their interpolated value; the others walk their own
    /// ray (engine/minmax/README.md, "Epipolar sampling"). 0 = a walk per pixel; else [1, 64].
    double sampleSpacing = 0.0;
    /// Epipolar sampling: the largest difference between a sample's ray length and a pixel's,
    /// as a fraction of the pixel's, for the pixel to take the samples' value; in [0, 1).
    double sampleDepthTolerance = 0.02;
    bool operator==(const MinmaxSettings&) const = default;
};

struct RaymarchSettings {
    uint32_t steps = 256;  ///< equal steps per camera ray, one shadow-map lookup each
    bool operator==(const RaymarchSettings&) const = default;
};

struct Settings {
    Method method = Method::Minmax;
    /// The form of every scattering pass: Fragment (the DX9 profile) or Compute (storage
    /// images, workgroups; docs/integration.md, "Fragment or compute, pass by pass").
    PassForm path = PassForm::Fragment;
    /// Per-pass overrides of `path`, as `volshadow render --pass-form NAME=FORM`: "raymarch",
    /// or a min-max pass: "rectify", "tree", "prefix", "scatter", "epipole", "unshadowed"
    /// (engine/passes/minmax/README.md). Another name, or PassForm::Transfer, is refused with
    /// volshadow::Error naming settings.passForms.
    std::map<std::string, PassForm> passForms;
    RaymarchSettings raymarch;
    MinmaxSettings minmax;
};

/// Throws volshadow::Error naming the field ("minmax.slices") of the first setting out of
/// range, with the value and the range.
void validate(const MinmaxSettings& settings);
void validate(const RaymarchSettings& settings);

}  // namespace volshadow
