// FloatImage basics and the comparison metrics, checked against hand-computed numbers.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "image/compare.hpp"

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

vs::FloatImage image2x1(std::vector<float> data) {
    vs::FloatImage image = vs::FloatImage::make(2, 1, {"R", "G"});
    image.data = std::move(data);
    return image;
}

TEST(ImageFloat, MakeAndAt) {
    vs::FloatImage image = vs::FloatImage::make(3, 2, {"R", "G", "B"}, 0.5f);
    EXPECT_EQ(image.channelCount(), 3u);
    EXPECT_EQ(image.data.size(), 18u);
    image.at(2, 1, 1) = 4.0f;
    EXPECT_EQ(image.data[(1 * 3 + 2) * 3 + 1], 4.0f);  // interleaved, row-major
    EXPECT_EQ(std::as_const(image).at(0, 0, 0), 0.5f);
    EXPECT_EQ(image.findChannel("B"), 2u);
    EXPECT_FALSE(image.findChannel("A"));
    EXPECT_THROW(image.at(3, 0, 0), vs::Error);
    EXPECT_THROW(image.at(0, 2, 0), vs::Error);
    EXPECT_THROW(image.at(0, 0, 3), vs::Error);
}

TEST(ImageFloat, CountNonFinite) {
    vs::FloatImage image = vs::FloatImage::make(2, 2, {"R", "G", "B"}, 1.0f);
    EXPECT_EQ(vs::countNonFinite(image), 0u);
    image.at(0, 0, 0) = kNaN;
    image.at(1, 1, 2) = kInf;
    image.at(1, 0, 1) = -kInf;
    image.at(0, 1, 1) = std::numeric_limits<float>::max();  // finite
    image.at(0, 1, 2) = std::numeric_limits<float>::denorm_min();
    EXPECT_EQ(vs::countNonFinite(image), 3u);
}

TEST(ImageCompare, HandComputedMetrics) {
    // |a - r| = 0, 0, 1, 1; sum |r| = 1 + 2 + 2 + 5 = 10.
    const vs::ImageDiff diff = vs::compareImages(image2x1({1, 2, 3, 4}), image2x1({1, 2, 2, 5}));
    EXPECT_DOUBLE_EQ(diff.relativeL1, 0.2);
    EXPECT_DOUBLE_EQ(diff.maxAbs, 1.0);
    EXPECT_DOUBLE_EQ(diff.rmse, std::sqrt(0.5));
    EXPECT_EQ(diff.comparedSamples, 4u);
    EXPECT_EQ(diff.nonFiniteA, 0u);
    EXPECT_EQ(diff.nonFiniteR, 0u);
    EXPECT_EQ(diff.worstX, 1u);  // first sample with the largest difference
    EXPECT_EQ(diff.worstY, 0u);
    EXPECT_EQ(diff.worstChannel, 0u);
}

TEST(ImageCompare, NegativeValuesUseMagnitudes) {
    // |a - r| = 2, 0, 0, 3; sum |r| = 1 + 1 + 0 + 2 = 4.
    const vs::ImageDiff diff =
        vs::compareImages(image2x1({1, -1, 0, 1}), image2x1({-1, -1, 0, -2}));
    EXPECT_DOUBLE_EQ(diff.relativeL1, 5.0 / 4.0);
    EXPECT_DOUBLE_EQ(diff.maxAbs, 3.0);
    EXPECT_DOUBLE_EQ(diff.rmse, std::sqrt(13.0 / 4.0));
    EXPECT_EQ(diff.worstX, 1u);
    EXPECT_EQ(diff.worstChannel, 1u);
}

TEST(ImageCompare, IdenticalImagesAreZero) {
    const vs::FloatImage image = image2x1({0.1f, -7.0f, 1e20f, 0.0f});
    const vs::ImageDiff diff = vs::compareImages(image, image);
    EXPECT_EQ(diff.relativeL1, 0.0);
    EXPECT_EQ(diff.maxAbs, 0.0);
    EXPECT_EQ(diff.rmse, 0.0);
}

TEST(ImageCompare, DoubleAccumulationOnLargeImages) {
    // 4M samples of 0.1 against 0.1 + 1e-3 : a float sum would drift well away from 0.01.
    const vs::FloatImage r = vs::FloatImage::make(2048, 2048, {"Y"}, 0.1f);
    const vs::FloatImage a = vs::FloatImage::make(2048, 2048, {"Y"}, 0.101f);
    const vs::ImageDiff diff = vs::compareImages(a, r);
    const double d = static_cast<double>(0.101f) - static_cast<double>(0.1f);
    EXPECT_NEAR(diff.relativeL1, d / static_cast<double>(0.1f), 1e-12);
    EXPECT_NEAR(diff.rmse, d, 1e-12);
}

TEST(ImageCompare, BlackReference) {
    EXPECT_EQ(vs::compareImages(image2x1({0, 0, 0, 0}), image2x1({0, 0, 0, 0})).relativeL1, 0.0);
    const vs::ImageDiff diff = vs::compareImages(image2x1({0, 0, 0, 0.5f}), image2x1({0, 0, 0, 0}));
    EXPECT_EQ(diff.relativeL1, std::numeric_limits<double>::infinity());
    EXPECT_DOUBLE_EQ(diff.maxAbs, 0.5);
    EXPECT_DOUBLE_EQ(diff.rmse, 0.25);
}

TEST(ImageCompare, MaskSelectsPixels) {
    const vs::FloatImage a = image2x1({1, 2, 3, 4});
    const vs::FloatImage r = image2x1({1, 2, 2, 5});
    const std::vector<uint8_t> firstOnly{1, 0};
    const vs::ImageDiff first = vs::compareImages(a, r, firstOnly);
    EXPECT_EQ(first.comparedSamples, 2u);
    EXPECT_EQ(first.relativeL1, 0.0);
    EXPECT_EQ(first.maxAbs, 0.0);

    const std::vector<uint8_t> secondOnly{0, 255};
    const vs::ImageDiff second = vs::compareImages(a, r, secondOnly);
    EXPECT_DOUBLE_EQ(second.relativeL1, 2.0 / 7.0);
    EXPECT_DOUBLE_EQ(second.rmse, 1.0);
    EXPECT_EQ(second.worstX, 1u);

    // A NaN outside the mask does not count.
    const vs::ImageDiff masked = vs::compareImages(image2x1({1, 2, kNaN, 4}), r, firstOnly);
    EXPECT_EQ(masked.nonFiniteA, 0u);
    EXPECT_EQ(masked.relativeL1, 0.0);

    const std::vector<uint8_t> wrongSize{1, 1, 1};
    EXPECT_THROW(vs::compareImages(a, r, wrongSize), vs::Error);
}

TEST(ImageCompare, NonFiniteMakesMetricsInfinite) {
    const vs::ImageDiff diff =
        vs::compareImages(image2x1({1, 2, kNaN, 9}), image2x1({1, kInf, kNaN, 5}));
    EXPECT_EQ(diff.nonFiniteA, 1u);
    EXPECT_EQ(diff.nonFiniteR, 2u);
    EXPECT_EQ(diff.relativeL1, std::numeric_limits<double>::infinity());
    EXPECT_EQ(diff.maxAbs, std::numeric_limits<double>::infinity());
    EXPECT_EQ(diff.rmse, std::numeric_limits<double>::infinity());
    EXPECT_EQ(diff.worstX, 0u);  // the first non-finite sample, not the 4-off one
    EXPECT_EQ(diff.worstChannel, 1u);
    EXPECT_FALSE(diff.relativeL1 < 0.01);  // the idiff trap: a NaN image must not pass
}

TEST(ImageCompare, MismatchesThrowNamingBoth) {
    const vs::FloatImage a = vs::FloatImage::make(2, 1, {"R", "G"});
    const vs::FloatImage tall = vs::FloatImage::make(1, 2, {"R", "G"});
    try {
        vs::compareImages(a, tall);
        ADD_FAILURE() << "expected vs::Error";
    } catch (const vs::Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("2x1"), std::string::npos) << message;
        EXPECT_NE(message.find("1x2"), std::string::npos) << message;
    }
    EXPECT_THROW(vs::compareImages(a, vs::FloatImage::make(2, 1, {"R", "B"})), vs::Error);
    EXPECT_THROW(vs::compareImages(a, vs::FloatImage::make(2, 1, {"Y"})), vs::Error);
    EXPECT_THROW(vs::diffImage(a, tall), vs::Error);
    vs::FloatImage broken = a;
    broken.data.pop_back();
    EXPECT_THROW(vs::compareImages(broken, a), vs::Error);
}

TEST(ImageCompare, DiffImage) {
    const vs::FloatImage diff =
        vs::diffImage(image2x1({1, -2, 3, kInf}), image2x1({1.5f, 2, 3, kInf}));
    EXPECT_EQ(diff.channels, (std::vector<std::string>{"R", "G"}));
    EXPECT_EQ(diff.data[0], 0.5f);
    EXPECT_EQ(diff.data[1], 4.0f);
    EXPECT_EQ(diff.data[2], 0.0f);
    EXPECT_TRUE(std::isnan(diff.data[3]));
}

}  // namespace
