#pragma once
// Settings of the 1D min-max mipmap method (algorithm.md sections 4-9), shared by the CPU
// emulation and the GPU passes. They are the public volshadow::MinmaxSettings
// (include/volshadow/settings.hpp, which documents each field); engine/minmax/README.md says
// what each one trades.

#include <cstdint>

#include "volshadow/settings.hpp"

namespace vs::minmax {

using volshadow::kMaxColumns;
using volshadow::kMaxTerms;
using volshadow::kMaxTextureSide;
using MinmaxSettings = volshadow::MinmaxSettings;

/// Throws vs::Error naming the field ("minmax.slices") of the first setting out of range.
void validateMinmaxSettings(const MinmaxSettings& settings);

/// The rectified map's columns for a frame: directionalColumns for a directional light when
/// it is set, columns otherwise.
uint32_t columnsFor(const MinmaxSettings& settings, bool directional);

/// The default SVD grid side for Henyey-Greenstein parameter g (algorithm.md section 5: the
/// phase peak must span several grid cells).
uint32_t svdGridForPhase(double g);

}  // namespace vs::minmax
