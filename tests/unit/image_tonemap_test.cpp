// The tone curve and sRGB encoding against values computed independently in double.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "image/tonemap.hpp"

namespace {

double srgbReference(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

TEST(ImageToneMap, SrgbTransferFunction) {
    EXPECT_EQ(vs::linearToSrgb(0.0f), 0.0f);
    EXPECT_EQ(vs::linearToSrgb(1.0f), 1.0f);
    EXPECT_EQ(vs::linearToSrgb(-1.0f), 0.0f);
    EXPECT_EQ(vs::linearToSrgb(7.0f), 1.0f);
    EXPECT_EQ(vs::linearToSrgb(std::numeric_limits<float>::quiet_NaN()), 0.0f);
    for (float x : {0.001f, 0.0031308f, 0.01f, 0.18f, 0.5f, 0.9f}) {
        EXPECT_NEAR(vs::linearToSrgb(x), srgbReference(x), 1e-6) << x;
    }
}

TEST(ImageToneMap, EncodeRoundsToNearest) {
    EXPECT_EQ(vs::encodeSrgb8(0.0f), 0);
    EXPECT_EQ(vs::encodeSrgb8(1.0f), 255);
    EXPECT_EQ(vs::encodeSrgb8(100.0f), 255);  // no tone curve here: clips
    EXPECT_EQ(vs::encodeSrgb8(0.5f), 188);    // 0.735357 * 255 = 187.52
    EXPECT_EQ(vs::encodeSrgb8(0.18f), 118);   // 0.461356 * 255 = 117.65
    for (int i = 0; i <= 1000; ++i) {
        const float x = static_cast<float>(i) / 1000.0f;
        EXPECT_EQ(vs::encodeSrgb8(x), static_cast<int>(std::lround(255.0 * srgbReference(x)))) << x;
    }
}

TEST(ImageToneMap, ReinhardCurveWithExposure) {
    EXPECT_EQ(vs::toneCurve(0.0f), 0.0f);
    EXPECT_EQ(vs::toneCurve(-3.0f), 0.0f);
    EXPECT_EQ(vs::toneCurve(std::numeric_limits<float>::quiet_NaN()), 0.0f);
    EXPECT_EQ(vs::toneCurve(std::numeric_limits<float>::infinity()), 1.0f);
    EXPECT_EQ(vs::toneCurve(3e38f, vs::ToneMap{10.0f}), 1.0f);  // overflows to inf
    EXPECT_FLOAT_EQ(vs::toneCurve(1.0f), 0.5f);
    EXPECT_FLOAT_EQ(vs::toneCurve(0.5f, vs::ToneMap{2.0f}), 0.5f);
    EXPECT_EQ(vs::toneCurve(5.0f, vs::ToneMap{0.0f}), 0.0f);
    EXPECT_EQ(vs::toneMapToSrgb8(0.18f), 109);
    EXPECT_EQ(vs::toneMapToSrgb8(1e30f), 255);
}

TEST(ImageToneMap, CurveIsMonotone) {
    float previous = 0.0f;
    for (float x = 1e-6f; x < 1e7f; x *= 1.01f) {
        const float t = vs::toneCurve(x);
        ASSERT_GE(t, previous) << x;
        ASSERT_LE(t, 1.0f) << x;
        previous = t;
    }
    int previousCode = 0;
    for (float x = 0.0f; x < 1000.0f; x += 0.01f) {
        const int code = vs::toneMapToSrgb8(x);
        ASSERT_GE(code, previousCode) << x;
        previousCode = code;
    }
    EXPECT_EQ(previousCode, 255);
}

}  // namespace
