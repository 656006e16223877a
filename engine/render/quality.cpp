#include "render/quality.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace vs::render {

namespace {

/// The shadow map of each quality, shared by every method so that images of one quality are
/// compared on one map (the reference's error is measured on the method's own map).
uint32_t shadowSizeFor(Quality quality) {
    switch (quality) {
        case Quality::Draft:
            return 512;
        case Quality::Balanced:
            return 1024;
        case Quality::High:
            return 2048;
    }
    return 1024;
}

}  // namespace

const char* toString(Quality quality) {
    switch (quality) {
        case Quality::Draft:
            return "draft";
        case Quality::Balanced:
            return "balanced";
        case Quality::High:
            return "high";
    }
    return "?";
}

std::optional<Quality> qualityNamed(std::string_view name) {
    for (const Quality quality : kQualities) {
        if (name == toString(quality)) {
            return quality;
        }
    }
    return std::nullopt;
}

QualitySettings qualitySettings(Method method, Quality quality) {
    // Chosen on the fronts of docs/data/sweep (docs/accuracy-vs-time.md, "Presets"): the
    // median same-map error over the five shipped scenes is near the preset's target.
    QualitySettings q;
    q.shadowSize = shadowSizeFor(quality);
    switch (method) {
        case Method::Reference:
            break;
        case Method::Raymarch:
            // 32 steps: 6% median; 256: 0.76%; 1024: 0.31% (projector's pattern 2.5%).
            q.steps = quality == Quality::Draft ? 32 : quality == Quality::Balanced ? 256 : 1024;
            break;
        case Method::Minmax:
        case Method::Incremental:
            // Draft is min-max's cheapest front point (about 1-2%; fewer slices, columns or
            // terms cost as much, since the traversal and the fixed passes dominate). High
            // keeps 1024 slices: a coloured spot light's per-row tables (projector) hold
            // slices x 3 channels x ceil(terms / 4) rows in a 4096-texel texture, so 2048
            // slices are refused there; the columns buy the accuracy instead.
            q.slices = quality == Quality::Draft ? 256 : 1024;
            q.columns = quality == Quality::Draft      ? 256
                        : quality == Quality::Balanced ? 1024
                                                       : 2048;
            // A directional light's columns are offsets h across its map: its error halves
            // with every doubling up to the DX9 limit (canopy, 256x256: 1.28% at 1024, 0.63% at
            // 2048, 0.37% at 4095) for a walk one level deeper and a longer rectify, so it
            // gets four times the columns (docs/results.md, "Columns for a directional light").
            q.directionalColumns = std::min(4 * *q.columns, volshadow::kMaxColumns);
            // Balanced and high: the fewest terms whose SVD residual is below 1e-4, at most 8
            // (grey tables of up to 8 terms run the two-lane-group walk, 2-4% dearer than 4):
            // colonnade keeps 4 (residual 6e-6; 3 give 4e-4), a point light takes 8
            // (window_room: residual 1.9% -> 0.5%, error 0.308% -> 0.228% at 256x256), and a
            // projector stays at the 4 its per-row sums hold at 1024 slices.
            if (quality == Quality::Draft) {
                q.terms = 2;
            } else {
                q.terms = 0;
                q.errorTarget = 1e-4;
                q.termsCap = 8;
            }
            // Epipolar sampling (the GPU passes only): at 512x512, every 4 pixels along a
            // slice, window_room's frame 157 -> 116 ms for 0.224% -> 0.226% and canopy's 265 ->
            // 183 ms for 0.373% -> 0.379%, 2.1x and 2.6x faster at 1024x1024 (docs/results.md,
            // "Epipolar sampling"). High walks every pixel.
            if (method == Method::Minmax && quality != Quality::High) {
                q.sampleSpacing = quality == Quality::Draft ? 8.0 : 4.0;
            }
            break;
    }
    return q;
}

std::string describeQuality(const QualitySettings& preset) {
    std::string out;
    const auto add = [&out](const char* what, const auto& value) {
        if (value) {
            out += fmt::format("{}{} {}", out.empty() ? "" : ", ", what, *value);
        }
    };
    add("steps", preset.steps);
    add("slices", preset.slices);
    add("columns", preset.columns);
    if (preset.directionalColumns.value_or(0) != 0) {  // 0: as the columns
        add("directional columns", preset.directionalColumns);
    }
    if (preset.terms == 0u && preset.errorTarget && preset.termsCap) {
        out += fmt::format("{}terms the fewest with SVD residual below {:g}, at most {}",
                           out.empty() ? "" : ", ", *preset.errorTarget, *preset.termsCap);
    } else {
        add("terms", preset.terms);
    }
    add("SVD grid", preset.svdGrid);
    add("epipole angle", preset.epipoleAngle);
    add("sample spacing", preset.sampleSpacing);
    add("shadow map", preset.shadowSize);
    return out;
}

void applyQuality(RenderSettings& settings, const QualitySettings& preset) {
    settings.shadowSize = preset.shadowSize.value_or(settings.shadowSize);
    settings.steps = preset.steps.value_or(settings.steps);
    minmax::MinmaxSettings& m = settings.minmax;
    m.slices = preset.slices.value_or(m.slices);
    m.columns = preset.columns.value_or(m.columns);
    m.directionalColumns = preset.directionalColumns.value_or(m.directionalColumns);
    m.terms = preset.terms.value_or(m.terms);
    m.errorTarget = preset.errorTarget.value_or(m.errorTarget);
    m.automaticTermsCap = preset.termsCap.value_or(m.automaticTermsCap);
    if (preset.svdGrid) {
        m.gridBeta = *preset.svdGrid;
        m.gridGamma = *preset.svdGrid;
    }
    m.epipoleAngle = preset.epipoleAngle.value_or(m.epipoleAngle);
    m.sampleSpacing = preset.sampleSpacing.value_or(m.sampleSpacing);
}

}  // namespace vs::render
