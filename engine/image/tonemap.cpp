#include "image/tonemap.hpp"

#include <cmath>

namespace vs {

float toneCurve(float linear, const ToneMap& toneMap) {
    // Written so that NaN (every comparison false) falls to 0.
    if (!(linear > 0.0f)) {
        return 0.0f;
    }
    const float v = linear * toneMap.exposure;
    if (!(v > 0.0f)) {
        return 0.0f;  // exposure 0 (or NaN)
    }
    if (std::isinf(v)) {
        return 1.0f;  // inf / (1 + inf) would be NaN
    }
    return v / (1.0f + v);
}

float linearToSrgb(float linear) {
    if (!(linear > 0.0f)) {
        return 0.0f;
    }
    if (linear >= 1.0f) {
        return 1.0f;
    }
    if (linear <= 0.0031308f) {
        return 12.92f * linear;
    }
    return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

uint8_t encodeSrgb8(float linear) {
    // linearToSrgb is in [0, 1], so this is round-half-up within [0, 255].
    return static_cast<uint8_t>(linearToSrgb(linear) * 255.0f + 0.5f);
}

uint8_t toneMapToSrgb8(float linear, const ToneMap& toneMap) {
    return encodeSrgb8(toneCurve(linear, toneMap));
}

}  // namespace vs
