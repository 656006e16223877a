#pragma once
// From linear scene radiance to 8-bit sRGB for looking at images (PNG output).
//
// Tone curve: v = max(x, 0) * exposure, then Reinhard per channel, t = v / (1 + v), then the
// sRGB transfer function, then round to nearest 8-bit value.
//
// Why Reinhard x/(1+x) rather than an ACES fit: this renderer's PNGs are for debugging, and
// Reinhard is strictly increasing and never clips a finite value, so a light of 5 and one of 50
// stay distinguishable (an ACES fit clips everything above ~7 to white). It has no fitted
// constants, so expected pixel values can be computed by hand in tests. The price: it is flat
// (linear 1.0 shows as sRGB 188, mid-grey 0.18 as 109); raise `exposure` for dark scenes.
// Applying it per channel (not to luminance) keeps it the same for grey and colour images and
// keeps every output channel in [0, 1]; bright colours drift towards white, which is acceptable
// for inspection. Numbers that matter are compared in linear EXR, never in PNG.

#include <cstdint>

namespace vs {

struct ToneMap {
    float exposure = 1.0f;  ///< linear scale applied before the curve; finite and >= 0
};

/// The tone curve above without the sRGB step: linear radiance -> display-linear [0, 1].
/// Negative input and NaN give 0, +inf gives 1.
float toneCurve(float linear, const ToneMap& toneMap = {});

/// The sRGB transfer function (IEC 61966-2-1) of a display-linear value, clamped to [0, 1]
/// first; NaN gives 0.
float linearToSrgb(float linear);

/// round(255 * linearToSrgb(linear)): a display-linear value to an 8-bit sRGB code. No tone
/// curve: values above 1 clip.
uint8_t encodeSrgb8(float linear);

/// encodeSrgb8(toneCurve(linear, toneMap)): what writeImage stores in a PNG.
uint8_t toneMapToSrgb8(float linear, const ToneMap& toneMap = {});

}  // namespace vs
