// The --quality presets (render/quality.hpp): what each sets for min-max, that a directional
// light gets four times the columns up to the DX9 limit, the automatic terms of balanced and
// high, and that applying a preset sets the settings it names and leaves the others.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "render/quality.hpp"

namespace {

using vs::render::Method;
using vs::render::Quality;

TEST(Quality, ADirectionalLightGetsFourTimesTheColumnsUpToTheTextureLimit) {
    const struct {
        Quality quality;
        uint32_t columns, directional;
    } expected[] = {
        {Quality::Draft, 256, 1024}, {Quality::Balanced, 1024, 4095}, {Quality::High, 2048, 4095}};
    for (const auto& e : expected) {
        SCOPED_TRACE(vs::render::toString(e.quality));
        for (const Method method : {Method::Minmax, Method::Incremental}) {
            const vs::render::QualitySettings q = vs::render::qualitySettings(method, e.quality);
            EXPECT_EQ(q.columns, e.columns);
            EXPECT_EQ(q.directionalColumns, e.directional);
            vs::render::RenderSettings s;
            vs::render::applyQuality(s, q);
            EXPECT_EQ(s.minmax.columns, e.columns);
            EXPECT_EQ(s.minmax.directionalColumns, e.directional);
            EXPECT_NE(vs::render::describeQuality(q).find(
                          fmt::format("directional columns {}", e.directional)),
                      std::string::npos)
                << vs::render::describeQuality(q);
        }
        // Balanced and high take the fewest terms below a 1e-4 SVD residual, at most 8 (the
        // two-lane-group walk); draft keeps 2.
        const vs::render::QualitySettings m =
            vs::render::qualitySettings(Method::Minmax, e.quality);
        if (e.quality == Quality::Draft) {
            EXPECT_EQ(m.terms, 2u);
            EXPECT_FALSE(m.termsCap.has_value());
        } else {
            EXPECT_EQ(m.terms, 0u);
            EXPECT_EQ(m.errorTarget, 1e-4);
            EXPECT_EQ(m.termsCap, 8u);
            vs::render::RenderSettings s;
            vs::render::applyQuality(s, m);
            EXPECT_EQ(s.minmax.terms, 0u);
            EXPECT_EQ(s.minmax.errorTarget, 1e-4);
            EXPECT_EQ(s.minmax.automaticTermsCap, 8u);
            EXPECT_NE(vs::render::describeQuality(m).find("at most 8"), std::string::npos)
                << vs::render::describeQuality(m);
        }
        // The ray march has no columns: the preset leaves them alone.
        vs::render::RenderSettings s;
        vs::render::applyQuality(s, vs::render::qualitySettings(Method::Raymarch, e.quality));
        EXPECT_EQ(s.minmax.directionalColumns, 0u);
    }
}

// Epipolar sampling: every 8 pixels at draft, 4 at balanced, a walk per pixel at high; the
// GPU min-max passes only (incremental integration runs on the CPU).
TEST(Quality, DraftAndBalancedSampleAlongTheSlices) {
    const struct {
        Quality quality;
        std::optional<double> spacing;
    } expected[] = {{Quality::Draft, 8.0}, {Quality::Balanced, 4.0}, {Quality::High, {}}};
    for (const auto& e : expected) {
        SCOPED_TRACE(vs::render::toString(e.quality));
        const vs::render::QualitySettings q =
            vs::render::qualitySettings(Method::Minmax, e.quality);
        EXPECT_EQ(q.sampleSpacing, e.spacing);
        vs::render::RenderSettings s;
        vs::render::applyQuality(s, q);
        EXPECT_EQ(s.minmax.sampleSpacing, e.spacing.value_or(0.0));
        EXPECT_EQ(vs::render::describeQuality(q).find("sample spacing") != std::string::npos,
                  e.spacing.has_value())
            << vs::render::describeQuality(q);
        EXPECT_FALSE(vs::render::qualitySettings(Method::Incremental, e.quality).sampleSpacing);
    }
}

// A preset whose directional columns were reset (a --columns given alone) leaves the setting
// at the caller's value and says nothing of it.
TEST(Quality, AResetDirectionalColumnsIsLeftToTheCaller) {
    vs::render::QualitySettings q = vs::render::qualitySettings(Method::Minmax, Quality::Balanced);
    q.directionalColumns = 0;
    vs::render::RenderSettings s;
    vs::render::applyQuality(s, q);
    EXPECT_EQ(s.minmax.directionalColumns, 0u);
    EXPECT_EQ(vs::render::describeQuality(q).find("directional"), std::string::npos)
        << vs::render::describeQuality(q);
}

}  // namespace
