#pragma once
// The quality presets of `volshadow render`, `graph` and `view` (--quality draft|balanced|high):
// per method, the settings that reached about 5%, 1% and 0.3% error on the measured
// accuracy-vs-time fronts of the shipped scenes (docs/accuracy-vs-time.md, which has the
// table of what each one set and measured). This file is their one definition; the sweep
// (volshadow-bench sweep) measures them beside its other points.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "render/render_settings.hpp"

namespace vs::render {

enum class Quality { Draft, Balanced, High };

inline constexpr std::array<Quality, 3> kQualities{Quality::Draft, Quality::Balanced,
                                                   Quality::High};
/// What the command line uses when --quality is not given.
inline constexpr Quality kDefaultQuality = Quality::Balanced;

const char* toString(Quality quality);
/// "draft", "balanced" or "high"; nullopt for anything else.
std::optional<Quality> qualityNamed(std::string_view name);

/// What a preset sets; an empty field keeps the caller's value (so that a flag given
/// explicitly on the command line wins over the preset).
struct QualitySettings {
    std::optional<uint32_t> shadowSize;
    std::optional<uint32_t> steps;  ///< the ray march's, and min-max's near-epipole march
    std::optional<uint32_t> slices;
    std::optional<uint32_t> columns;
    std::optional<uint32_t> directionalColumns;  ///< a directional light's; 0: `columns`
    std::optional<uint32_t> terms;  ///< 0: the fewest meeting errorTarget, at most termsCap
    std::optional<double> errorTarget;
    std::optional<uint32_t> termsCap;  ///< MinmaxSettings::automaticTermsCap
    std::optional<uint32_t> svdGrid;   ///< both sides of the SVD grid; 0: from the phase's |g|
    std::optional<double> epipoleAngle;
    std::optional<double> sampleSpacing;  ///< MinmaxSettings::sampleSpacing (min-max only)
};

/// The preset `quality` of `method`. The reference has only its shadow map from it (the
/// one its comparisons share with the other methods at that quality).
QualitySettings qualitySettings(Method method, Quality quality);

/// "slices 1024, columns 1024, terms 4, shadow map 1024": what `preset` sets, for --help.
std::string describeQuality(const QualitySettings& preset);

/// Sets in `settings` every field `preset` holds.
void applyQuality(RenderSettings& settings, const QualitySettings& preset);

}  // namespace vs::render
