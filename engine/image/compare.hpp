#pragma once
// Image comparison for tests and reference checks. Our own metric rather than idiff, which
// passes images full of NaN (see shared/notes/platform.md): here a NaN or infinity anywhere in
// the compared region makes every error metric +inf, so `diff.relativeL1 < tolerance` fails.

#include <cstddef>
#include <cstdint>
#include <span>

#include "image/float_image.hpp"

namespace vs {

struct ImageDiff {
    /// sum |a - r| / sum |r| over every compared sample, all channels together. When sum |r| is
    /// 0 (a black reference) it is 0 if `a` is black too and +inf otherwise: relative error
    /// against nothing is unbounded, so look at maxAbs for black references.
    double relativeL1 = 0.0;
    double maxAbs = 0.0;  ///< largest |a - r|
    double rmse = 0.0;    ///< sqrt(mean (a - r)^2) over compared samples
    /// Non-finite samples of `a` and of the reference in the compared region. When either is
    /// non-zero, relativeL1, maxAbs and rmse are +inf and worst* is the first such sample.
    size_t nonFiniteA = 0;
    size_t nonFiniteR = 0;
    size_t comparedSamples = 0;  ///< samples inside the mask (pixels * channels)
    uint32_t worstX = 0;         ///< where maxAbs is (first such sample in row order)
    uint32_t worstY = 0;
    uint32_t worstChannel = 0;
};

/// Compares `a` with `reference` sample by sample, accumulating in double. `mask`, if not
/// empty, has one byte per pixel (row-major, row 0 on top); pixels whose byte is 0 are skipped.
/// Throws vs::Error when sizes, channel names or the mask size differ, naming both.
ImageDiff compareImages(const FloatImage& a, const FloatImage& reference,
                        std::span<const uint8_t> mask = {});

/// |a - r| per sample with a's channel names, for a developer to look at (write it as EXR).
/// NaN and infinities propagate (inf - inf gives NaN). Throws like compareImages.
FloatImage diffImage(const FloatImage& a, const FloatImage& reference);

}  // namespace vs
