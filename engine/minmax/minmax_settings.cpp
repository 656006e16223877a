#include "minmax/minmax_settings.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vs::minmax {

void validateMinmaxSettings(const MinmaxSettings& s) {
    if (s.slices < 1 || s.slices > kMaxTextureSide) {
        failField("minmax.slices", s.slices, "not in [1, {}]", kMaxTextureSide);
    }
    // The prefix-sum tables have columns + 1 texels per row.
    if (s.columns < 1 || s.columns > kMaxColumns) {
        failField("minmax.columns", s.columns,
                  "not in [1, {}] (the prefix-sum tables need columns + 1 texels)", kMaxColumns);
    }
    if (s.directionalColumns > kMaxColumns) {
        failField("minmax.directionalColumns", s.directionalColumns,
                  "not 0 (minmax.columns) or in [1, {}] (the prefix-sum tables need columns + 1 "
                  "texels)",
                  kMaxColumns);
    }
    if (s.terms > kMaxTerms) {
        failField("minmax.terms", s.terms, "more than {}", kMaxTerms);
    }
    if (s.automaticTermsCap < 1 || s.automaticTermsCap > kMaxTerms) {
        failField("minmax.automaticTermsCap", s.automaticTermsCap, "not in [1, {}]", kMaxTerms);
    }
    if (s.terms == 0 && !(s.errorTarget > 0.0 && s.errorTarget < 1.0)) {
        failField("minmax.errorTarget", s.errorTarget,
                  "not in (0, 1) (it is used because minmax.terms is 0)");
    }
    if (s.gridBeta != 0 && (s.gridBeta < 8 || s.gridBeta > 1024)) {
        failField("minmax.gridBeta", s.gridBeta, "not 0 (automatic) or in [8, 1024]");
    }
    if (s.gridGamma != 0 && (s.gridGamma < 8 || s.gridGamma > 1024)) {
        failField("minmax.gridGamma", s.gridGamma, "not 0 (automatic) or in [8, 1024]");
    }
    const uint32_t smallest =
        std::min(s.gridBeta == 0 ? 64u : s.gridBeta, s.gridGamma == 0 ? 64u : s.gridGamma);
    if (s.terms > smallest) {
        failField("minmax.terms", s.terms,
                  "more than the SVD grid's smaller side {} (minmax.gridBeta, minmax.gridGamma)",
                  smallest);
    }
    if (s.betaTableSize < 2 || s.betaTableSize > kMaxTextureSide) {
        failField("minmax.betaTableSize", s.betaTableSize, "not in [2, {}]", kMaxTextureSide);
    }
    if (!(s.epipoleAngle >= 0.0 && s.epipoleAngle < 0.5)) {
        failField("minmax.epipoleAngle", s.epipoleAngle, "not in [0, 0.5) radians");
    }
    if (!(s.outerColumnRatio >= 1.0 && s.outerColumnRatio <= 64.0)) {
        failField("minmax.outerColumnRatio", s.outerColumnRatio, "not in [1, 64]");
    }
    if (!(s.minRaySpan >= 0.0 && s.minRaySpan < 1.0)) {
        failField("minmax.minRaySpan", s.minRaySpan, "not in [0, 1)");
    }
    if (!(s.tailCells >= 0.0 && s.tailCells <= 64.0)) {
        failField("minmax.tailCells", s.tailCells, "not in [0, 64]");
    }
    if (s.maxIterations < 1 || s.maxIterations > 65536) {
        failField("minmax.maxIterations", s.maxIterations, "not in [1, 65536]");
    }
    if (s.fallbackSteps < 1 || s.fallbackSteps > kMaxTextureSide) {
        failField("minmax.fallbackSteps", s.fallbackSteps, "not in [1, {}]", kMaxTextureSide);
    }
    if (!(s.sampleSpacing == 0.0 || (s.sampleSpacing >= 1.0 && s.sampleSpacing <= 64.0))) {
        failField("minmax.sampleSpacing", s.sampleSpacing,
                  "not 0 (a walk per pixel) or in [1, 64] pixels");
    }
    if (!(s.sampleDepthTolerance >= 0.0 && s.sampleDepthTolerance < 1.0)) {
        failField("minmax.sampleDepthTolerance", s.sampleDepthTolerance, "not in [0, 1)");
    }
}

uint32_t columnsFor(const MinmaxSettings& settings, bool directional) {
    return directional && settings.directionalColumns != 0 ? settings.directionalColumns
                                                           : settings.columns;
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

namespace volshadow {

void validate(const MinmaxSettings& settings) {
    vs::minmax::validateMinmaxSettings(settings);
}

}  // namespace volshadow
