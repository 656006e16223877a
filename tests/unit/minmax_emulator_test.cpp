// The CPU emulation of the min-max method against the reference integrator on small scenes
// built in code, with the same shadow map and the same surface distances: accuracy per light
// type, convergence with terms, slices and columns, the epipole on and off screen, no seam at
// the near-epipole switch, and no NaN or Inf.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

#include "image/float_image.hpp"
#include "minmax/minmax_emulator.hpp"
#include "reference/camera_rays.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/visibility.hpp"
#include "support/cpu_fixture.hpp"

namespace {

using vs::minmax::MinmaxSettings;

constexpr uint32_t kWidth = vs::test::kCpuFixtureWidth;
constexpr uint32_t kHeight = vs::test::kCpuFixtureHeight;
using vs::test::cpuFixture;
using vs::test::relativeL1;
using Fixture = vs::test::CpuFixture;

MinmaxSettings smallSettings(uint32_t slices = 256, uint32_t columns = 256, uint32_t terms = 4) {
    MinmaxSettings s;
    s.slices = slices;
    s.columns = columns;
    s.terms = terms;
    return s;
}

double emulatorError(const std::string& name, const MinmaxSettings& s,
                     vs::minmax::MinmaxStats* stats = nullptr, vs::FloatImage* out = nullptr) {
    const Fixture& f = cpuFixture(name);
    vs::minmax::MinmaxStats local;
    const auto t0 = std::chrono::steady_clock::now();
    const vs::FloatImage image =
        vs::minmax::renderMinmaxCpu(f.scene, kWidth, kHeight, f.surfaces, f.map(), s, &local);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(vs::countNonFinite(image), 0u) << name;
    const double e = relativeL1(image, f.reference);
    std::printf(
        "[%s] slices %u columns %u terms %u: rel L1 %.3f%%, epipole px %zu, bound hits "
        "%zu, mean iterations %.1f, residual %.2e, %.2f s\n",
        name.c_str(), s.slices, s.columns, s.terms, 100 * e, local.epipolePixels, local.boundHits,
        double(local.iterations) / double(local.pixels - local.epipolePixels), local.residual,
        seconds);
    if (stats) {
        *stats = local;
    }
    if (out) {
        *out = image;
    }
    return e;
}

// The scenes' shadows matter: without them the image changes by this much, so the 2% bound
// below is a statement about the shadows, not only about the unshadowed integral.
double shadowWeight(const std::string& name) {
    const Fixture& f = cpuFixture(name);
    const vs::reference::AlwaysLit lit;
    vs::reference::IntegratorOptions options;
    options.relativeTolerance = 1e-5;
    return relativeL1(
        f.reference,
        vs::reference::renderReference(f.scene, kWidth, kHeight, f.surfaces, lit, options).scatter);
}

void expectMatches(std::initializer_list<const char*> names, double bound = 0.02) {
    for (const char* name : names) {
        const vs::minmax::EpipolarSetup setup =
            vs::minmax::makeEpipolarSetup(cpuFixture(name).scene, kWidth, kHeight, smallSettings());
        std::printf("[%s] epipole on screen %d, anti-epipole on screen %d\n", name,
                    setup.epipoleOnScreen, setup.antiEpipoleOnScreen);
        EXPECT_LT(emulatorError(name, smallSettings()), bound) << name;
    }
}

TEST(MinmaxEmulator, GrateScenesHaveStrongShadows) {
    for (const char* name : {"grate point", "grate spot", "grate directional"}) {
        const double w = shadowWeight(name);
        std::printf("[%s] shadows remove %.1f%% of the light\n", name, 100 * w);
        EXPECT_GT(w, 0.1) << name;
    }
}

TEST(MinmaxEmulator, PointLightMatchesTheReference) {
    expectMatches({"point", "grate point", "empty"});
}

TEST(MinmaxEmulator, PointLightEpipoleOnScreenAndBehind) {
    expectMatches({"point facing", "grate point facing", "grate point away"});
    const auto onScreen = vs::minmax::makeEpipolarSetup(cpuFixture("grate point facing").scene,
                                                        kWidth, kHeight, smallSettings());
    EXPECT_TRUE(onScreen.epipoleOnScreen);
    const auto behind = vs::minmax::makeEpipolarSetup(cpuFixture("grate point away").scene, kWidth,
                                                      kHeight, smallSettings());
    EXPECT_TRUE(behind.antiEpipoleOnScreen);
}

TEST(MinmaxEmulator, SpotLightTexturedPathMatchesTheReference) {
    expectMatches({"spot", "grate spot", "spot facing", "grate spot facing"});
}

TEST(MinmaxEmulator, DirectionalLightMatchesTheReference) {
    expectMatches(
        {"directional", "grate directional", "grate directional facing", "grate directional away"});
}

TEST(MinmaxEmulator, ErrorFallsWithTermsSlicesAndColumns) {
    // Each sweep on the scene whose error that setting dominates.
    const auto sweep = [](const char* name, std::initializer_list<MinmaxSettings> settings) {
        double last = 1e9;
        for (const MinmaxSettings& s : settings) {
            const double e = emulatorError(name, s);
            EXPECT_LT(e, last) << name << " slices " << s.slices << " columns " << s.columns
                               << " terms " << s.terms;
            last = e;
        }
    };
    sweep("spot",
          {smallSettings(256, 256, 1), smallSettings(256, 256, 2), smallSettings(256, 256, 4)});
    sweep("spot",
          {smallSettings(64, 256, 4), smallSettings(128, 256, 4), smallSettings(256, 256, 4)});
    sweep("grate point",
          {smallSettings(256, 64, 4), smallSettings(256, 128, 4), smallSettings(256, 256, 4)});
}

// Which pixels the emulator ray-marches, and the ring of traversed pixels within `ring`
// pixels of them (where a seam would show).
struct SwitchMasks {
    std::vector<uint8_t> marched, nearby;
    size_t marchedCount = 0, nearbyCount = 0;
};

SwitchMasks switchMasks(const std::string& name, const MinmaxSettings& s, int ring) {
    const Fixture& f = cpuFixture(name);
    const vs::minmax::MinmaxFrame frame =
        vs::minmax::prepareMinmaxFrame(f.scene, kWidth, kHeight, f.map(), s);
    SwitchMasks m;
    m.marched.assign(size_t{kWidth} * kHeight, 0);
    m.nearby.assign(size_t{kWidth} * kHeight, 0);
    for (uint32_t y = 0; y < kHeight; ++y) {
        for (uint32_t x = 0; x < kWidth; ++x) {
            const glm::dvec3 v =
                vs::reference::cameraRayDirection(f.scene.camera, kWidth, kHeight, x, y);
            const auto far = float(vs::reference::farPlaneDistance(f.scene.camera, v));
            m.marched[size_t{y} * kWidth + x] = vs::minmax::rayMarched(frame, s, glm::vec3(v), far);
            m.marchedCount += m.marched[size_t{y} * kWidth + x];
        }
    }
    for (int y = 0; y < int(kHeight); ++y) {
        for (int x = 0; x < int(kWidth); ++x) {
            if (m.marched[size_t(y) * kWidth + x]) {
                continue;
            }
            bool close = false;
            for (int dy = -ring; dy <= ring && !close; ++dy) {
                for (int dx = -ring; dx <= ring && !close; ++dx) {
                    const int xx = x + dx, yy = y + dy;
                    close = xx >= 0 && yy >= 0 && xx < int(kWidth) && yy < int(kHeight) &&
                            m.marched[size_t(yy) * kWidth + xx];
                }
            }
            m.nearby[size_t(y) * kWidth + x] = close;
            m.nearbyCount += close;
        }
    }
    return m;
}

// Relative L1 over the pixels where mask[i] == want.
double maskedError(const std::string& name, const vs::FloatImage& image,
                   const std::vector<uint8_t>& mask, uint8_t want = 1) {
    const vs::FloatImage& r = cpuFixture(name).reference;
    double err = 0.0, total = 0.0;
    for (size_t p = 0; p < mask.size(); ++p) {
        if (mask[p] != want) {
            continue;
        }
        for (size_t c = 0; c < 3; ++c) {
            err += std::abs(double(image.data[p * 3 + c]) - double(r.data[p * 3 + c]));
            total += std::abs(double(r.data[p * 3 + c]));
        }
    }
    return total > 0.0 ? err / total : 0.0;
}

struct SeamNumbers {
    double marched = 0.0, ring = 0.0, rest = 0.0, whole = 0.0;
};

SeamNumbers seamNumbers(const std::string& name, const MinmaxSettings& s) {
    vs::FloatImage image;
    vs::minmax::MinmaxStats stats;
    SeamNumbers n;
    n.whole = emulatorError(name, s, &stats, &image);
    const SwitchMasks m = switchMasks(name, s, 3);
    EXPECT_EQ(m.marchedCount, stats.epipolePixels);
    std::vector<uint8_t> rest(m.marched.size());
    for (size_t i = 0; i < rest.size(); ++i) {
        rest[i] = !m.marched[i] && !m.nearby[i];
    }
    n.marched = maskedError(name, image, m.marched);
    n.ring = maskedError(name, image, m.nearby);
    n.rest = maskedError(name, image, rest);
    std::printf(
        "[%s] ray-marched %.3f%% (%zu px), traversed within 3 px of them %.3f%% (%zu px), "
        "rest %.3f%%\n",
        name.c_str(), 100 * n.marched, m.marchedCount, 100 * n.ring, m.nearbyCount, 100 * n.rest);
    return n;
}

TEST(MinmaxEmulator, NoSeamAtTheEpipoleSwitch) {
    // The epipole of point and spot lights, default switch settings.
    for (const char* name : {"point facing", "grate point facing", "grate spot facing"}) {
        MinmaxSettings s = smallSettings();
        s.epipoleAngle = 0.05;  // a disc of about 4 pixels' radius
        const SeamNumbers n = seamNumbers(name, s);
        EXPECT_LT(n.marched, 1e-3) << name;
        EXPECT_LT(n.ring, 0.02) << name;  // the same bound as the whole image
        EXPECT_LT(n.ring, std::max(2.0 * n.rest, 0.005)) << name;
    }
    // The anti-epipole of a point light squeezes whole rays into a sliver of the tables'
    // gamma range: the pixels beyond the minRaySpan disc need more terms than elsewhere (4
    // terms leave about 4% there; README).
    {
        MinmaxSettings s = smallSettings(256, 256, 8);
        const SeamNumbers n = seamNumbers("grate point away", s);
        EXPECT_LT(n.marched, 1e-3);
        EXPECT_LT(n.ring, 0.02);
    }
    // A directional light's rays near its epipole and anti-epipole cross few columns: the
    // ring needs the default column count (256 columns leave about 4% there).
    for (const char* name : {"grate directional facing", "grate directional away"}) {
        MinmaxSettings s = smallSettings(256, 1024, 4);
        const SeamNumbers n = seamNumbers(name, s);
        EXPECT_LT(n.marched, 1e-3) << name;
        EXPECT_LT(n.ring, 0.02) << name;
    }
}

TEST(MinmaxEmulator, IterationBoundFallsBackToTheMarch) {
    const char* name = "grate point";
    MinmaxSettings s = smallSettings();
    vs::FloatImage full, exact, coarse;
    vs::minmax::MinmaxStats stats;
    emulatorError(name, s, &stats, &full);
    EXPECT_EQ(stats.boundHits, 0u);
    s.maxIterations = 16;
    s.fallbackSteps = 256;  // one column per step: the march is exact
    emulatorError(name, s, &stats, &exact);
    EXPECT_GT(stats.boundHits, stats.pixels / 4);
    ASSERT_EQ(exact.data.size(), full.data.size());
    for (size_t i = 0; i < full.data.size(); ++i) {
        EXPECT_NEAR(exact.data[i], full.data[i], 1e-5f * std::abs(full.data[i]) + 1e-12f) << i;
    }
    s.fallbackSteps = 64;  // four columns per step
    EXPECT_LT(emulatorError(name, s, &stats, &coarse), 0.02);
    EXPECT_GT(stats.boundHits, stats.pixels / 4);
}

TEST(MinmaxEmulator, ExtremesStayFinite) {
    const Fixture& f = cpuFixture("grate point facing");
    const auto render = [&](const vs::scene::Scene& scene, uint32_t w, uint32_t h,
                            const MinmaxSettings& s) {
        const vs::FloatImage image = vs::minmax::renderMinmaxCpu(
            scene, w, h, vs::reference::noSurfaces(), f.map(), s, nullptr);
        EXPECT_EQ(vs::countNonFinite(image), 0u) << w << "x" << h;
        return image;
    };
    vs::scene::Scene dense = f.scene;
    dense.medium->sigmaA = glm::dvec3(8.0, 10.0, 12.0);  // sigma_t D ~ 25: exp underflows
    render(dense, 24, 18, smallSettings(64, 64, 4));
    vs::scene::Scene thin = f.scene;
    thin.medium = vs::scene::Medium{glm::dvec3(1e-7), glm::dvec3(0.0), 0.0};
    render(thin, 24, 18, smallSettings(64, 64, 4));
    vs::scene::Scene strong = f.scene;
    strong.medium->g = 0.95;
    render(strong, 24, 18, smallSettings(64, 64, 8));
    vs::scene::Scene none = f.scene;
    none.medium->sigmaS = glm::dvec3(0.0);
    EXPECT_EQ(render(none, 8, 6, smallSettings()).data, std::vector<float>(8 * 6 * 3, 0.0f));
    render(f.scene, 1, 1, smallSettings(1, 1, 1));
    render(f.scene, 3, 2, smallSettings(3, 7, 2));
    vs::scene::Scene atLight = f.scene;  // D -> 0
    atLight.camera.position = atLight.light.position + glm::dvec3(1e-9, 0.0, 0.0);
    render(atLight, 16, 12, smallSettings(64, 64, 4));
}

}  // namespace
