// Display encoding of linear radiance: exposure, Reinhard x/(1+x) per channel, sRGB. The same
// curve as engine/image/tonemap.cpp (the CPU PNG path), so every path gives the same codes.

float displayEncode(float linear, float exposure) {
    // Negative, zero and NaN (all comparisons false) go to black.
    if (!(linear > 0.0)) {
        return 0.0;
    }
    float v = linear * exposure;
    float tone = v / (1.0 + v);
    if (isinf(v)) {
        tone = 1.0;
    }
    if (tone <= 0.0031308) {
        return 12.92 * tone;
    }
    return min(1.055 * pow(tone, 1.0 / 2.4) - 0.055, 1.0);
}
