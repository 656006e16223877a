#include "minmax/minmax_settings.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vs::minmax {

void validateMinmaxSettings(const MinmaxSettings& s) {
    if (s.slices < 1 || s.slices > kMaxTextureSide) {
        fail("--slices {} is not in [1, {}]", s.slices, kMaxTextureSide);
    }
    // The prefix-sum tables have columns + 1 texels per row.
    if (s.columns < 1 || s.columns + 1 > kMaxTextureSide) {
        fail("--columns {} is not in [1, {}] (the prefix-sum tables need columns + 1 texels)",
             s.columns, kMaxTextureSide - 1);
    }
    if (s.terms > kMaxTerms) {
        fail("--terms {} is more than {}", s.terms, kMaxTerms);
    }
    if (s.terms == 0 && !(s.errorTarget > 0.0 && s.errorTarget < 1.0)) {
        fail("--error-target {} is not in (0, 1) (it is used because --terms is 0)", s.errorTarget);
    }
    for (const uint32_t grid : {s.gridBeta, s.gridGamma}) {
        if (grid != 0 && (grid < 8 || grid > 1024)) {
            fail("--svd-grid {} is not 0 (automatic) or in [8, 1024]", grid);
        }
    }
    const uint32_t smallest =
        std::min(s.gridBeta == 0 ? 64u : s.gridBeta, s.gridGamma == 0 ? 64u : s.gridGamma);
    if (s.terms > smallest) {
        fail("--terms {} is more than the SVD grid's smaller side {} (--svd-grid)", s.terms,
             smallest);
    }
    if (s.betaTableSize < 2 || s.betaTableSize > kMaxTextureSide) {
        fail("MinmaxSettings::betaTableSize {} is not in [2, {}]", s.betaTableSize,
             kMaxTextureSide);
    }
    if (!(s.epipoleAngle >= 0.0 && s.epipoleAngle < 0.5)) {
        fail("--epipole-angle {} is not in [0, 0.5) radians", s.epipoleAngle);
    }
    if (!(s.minRaySpan >= 0.0 && s.minRaySpan < 1.0)) {
        fail("MinmaxSettings::minRaySpan {} is not in [0, 1)", s.minRaySpan);
    }
    if (!(s.tailCells >= 0.0 && s.tailCells <= 64.0)) {
        fail("--tail-cells {} is not in [0, 64]", s.tailCells);
    }
    if (s.maxIterations < 1 || s.maxIterations > 65536) {
        fail("--max-iterations {} is not in [1, 65536]", s.maxIterations);
    }
    if (s.fallbackSteps < 1 || s.fallbackSteps > kMaxTextureSide) {
        fail("MinmaxSettings::fallbackSteps {} is not in [1, {}]", s.fallbackSteps,
             kMaxTextureSide);
    }
}

uint32_t svdGridForPhase(double g) {
    const double a = std::abs(g);
    if (a <= 0.5) {
        return 64;
    }
    if (a <= 0.8) {
        return 128;
    }
    return 256;
}

}  // namespace vs::minmax
