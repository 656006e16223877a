// Incremental integration (engine/minmax/incremental_*) on scenes built in code, with the same
// shadow map and surfaces as the CPU reference: its partial-sum tree and lit runs against brute
// force, the image against the reference and against the min-max emulation, independence of
// the thread count, the closed form of algorithm.md section 3, and bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "image/float_image.hpp"
#include "minmax/fallback_march.hpp"
#include "minmax/incremental_integration.hpp"
#include "minmax/incremental_runs.hpp"
#include "minmax/incremental_tree.hpp"
#include "minmax/minmax_emulator.hpp"
#include "reference/camera_rays.hpp"
#include "reference/closed_form.hpp"
#include "support/cpu_fixture.hpp"

namespace {

using vs::minmax::MinmaxSettings;
using vs::test::cpuFixture;
using vs::test::kCpuFixtureHeight;
using vs::test::kCpuFixtureWidth;

MinmaxSettings smallSettings() {
    MinmaxSettings s;
    s.slices = 256;
    s.columns = 256;
    s.terms = 4;
    return s;
}

vs::minmax::IncrementalImages incremental(const std::string& name, const MinmaxSettings& s,
                                          uint32_t threads = 2,
                                          vs::minmax::IncrementalStats* stats = nullptr) {
    const vs::test::CpuFixture& f = cpuFixture(name);
    vs::minmax::IncrementalStats local;
    vs::minmax::IncrementalImages images = vs::minmax::renderIncrementalCpu(
        f.scene, kCpuFixtureWidth, kCpuFixtureHeight, f.surfaces, f.map(), s, threads, &local);
    EXPECT_EQ(vs::countNonFinite(images.scatter), 0u) << name;
    std::printf(
        "[%s] incremental: %zu slices, %zu columns, %zu removals, %zu marched px, %u terms, "
        "%.1f ms (%u threads)\n",
        name.c_str(), local.slices, local.columns, local.removals, local.marchedPixels, local.terms,
        local.totalMs, threads);
    if (stats) {
        *stats = local;
    }
    return images;
}

TEST(IncrementalTree, PrefixSumsFollowRemovals) {
    // Against the sums of the columns still in, after every removal, for every prefix; a
    // column count that is not a power of two exercises the tree's incomplete right edge.
    constexpr uint32_t kColumns = 37;
    constexpr uint32_t kWidthValues = 3;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    std::vector<double> weights(kColumns * kWidthValues);
    for (double& w : weights) {
        w = value(random);
    }
    vs::minmax::PartialSumTree tree(weights, kColumns, kWidthValues);
    std::vector<bool> in(kColumns, true);
    std::vector<uint32_t> order(kColumns);
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), random);
    std::vector<double> sums(kWidthValues);
    for (size_t step = 0; step <= kColumns; ++step) {
        for (uint32_t end = 0; end <= kColumns; ++end) {
            tree.prefix(end, sums);
            for (uint32_t k = 0; k < kWidthValues; ++k) {
                double expected = 0.0;
                for (uint32_t j = 0; j < end; ++j) {
                    expected += in[j] ? weights[j * kWidthValues + k] : 0.0;
                }
                // Double rounding of at most 2 log2(37) additions of values below 37.
                EXPECT_NEAR(sums[k], expected, 1e-12) << "step " << step << " end " << end;
            }
        }
        if (step < kColumns) {
            tree.remove(order[step]);
            in[order[step]] = false;
        }
    }
}

TEST(IncrementalRuns, RunsFollowRemovals) {
    constexpr uint32_t kColumns = 29;
    std::mt19937 random(11);
    vs::minmax::LitRuns runs(kColumns);
    std::vector<bool> lit(kColumns, true);
    std::vector<uint32_t> order(kColumns);
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), random);
    for (size_t step = 0; step <= kColumns; ++step) {
        for (uint32_t end = 0; end <= kColumns; ++end) {
            std::vector<std::pair<uint32_t, uint32_t>> expected, found;
            for (uint32_t j = 0; j < end; ++j) {
                if (!lit[j]) {
                    continue;
                }
                if (!expected.empty() && expected.back().second == j) {
                    expected.back().second = j + 1;
                } else {
                    expected.emplace_back(j, j + 1);
                }
            }
            runs.forEachBefore(end, [&](uint32_t a, uint32_t b) { found.emplace_back(a, b); });
            EXPECT_EQ(found, expected) << "step " << step << " end " << end;
        }
        if (step < kColumns) {
            runs.remove(order[step]);
            lit[order[step]] = false;
        }
    }
    EXPECT_EQ(runs.size(), 0u);
    EXPECT_THROW(runs.remove(3), vs::Error);  // already shadowed
}

TEST(Incremental, MatchesTheReference) {
    // Relative L1 of the scatter image against the reference on the same map, 256 slices x 256
    // columns, N = 4. Each bound is the measured error times 1.5: what is left is min-max's
    // discretisation (columns at occluder edges, T from the nearest row, SVD terms), which
    // incremental integration shares (the next test).
    const std::pair<const char*, double> cases[] = {
        {"spot", 0.0075},                     // measured 0.47%
        {"grate spot", 0.016},                // 1.10%
        {"spot facing", 0.0065},              // 0.42%
        {"point", 0.0009},                    // 0.057%
        {"grate point", 0.009},               // 0.60%
        {"point facing", 0.0013},             // 0.082%
        {"directional", 0.0002},              // 0.013%
        {"grate directional", 0.012},         // 0.81%
        {"grate directional facing", 0.025},  // 1.66%
    };
    for (const auto& [name, bound] : cases) {
        const vs::FloatImage image = incremental(name, smallSettings()).scatter;
        const double e = vs::test::relativeL1(image, cpuFixture(name).reference);
        std::printf("[%s] incremental vs reference: rel L1 %.4f%%\n", name, 100 * e);
        EXPECT_LT(e, bound) << name;
    }
}

TEST(Incremental, SumsTheLitColumnsOfTheMinmaxTraversal) {
    // With no bound hit, both methods sum, for every traversed pixel, the same lit columns
    // {j < c_end : S[j] > beta} and the same partial column (lit over [c_end, x_end] iff
    // S[c_last] > beta), on the same rectified map, B table and per-column integrals; the
    // near-epipole pixels go through the same fallback. So:
    // - directional light: the same maximal runs in the same order through the same float
    //   closed form: equal bit for bit;
    // - point and spot lights: they differ by float rounding alone, the traversal's
    //   P(x_b) - P(x_a) of float prefix tables against the tree's double sums of float
    //   per-column integrals. Measured at most 6.3e-7 relative per sample (about 10 float
    //   ulps, 2^-24 = 6e-8); the bound is 3x that.
    for (const char* name :
         {"spot", "grate spot", "spot facing", "grate spot facing", "point", "grate point",
          "grate point away", "directional", "grate directional", "grate directional facing"}) {
        MinmaxSettings s = smallSettings();
        s.maxIterations = 65536;  // no bound hit: the traversal is exact per column too
        const vs::test::CpuFixture& f = cpuFixture(name);
        vs::minmax::MinmaxStats stats;
        const vs::FloatImage minmax = vs::minmax::renderMinmaxCpu(
            f.scene, kCpuFixtureWidth, kCpuFixtureHeight, f.surfaces, f.map(), s, &stats);
        ASSERT_EQ(stats.boundHits, 0u) << name;
        const vs::FloatImage mine = incremental(name, s).scatter;
        if (f.scene.light.type == vs::scene::LightType::Directional) {
            EXPECT_EQ(mine.data, minmax.data) << name;
        }
        double maxRelative = 0.0, sumDiff = 0.0, sum = 0.0;
        for (size_t i = 0; i < mine.data.size(); ++i) {
            const double a = mine.data[i], b = minmax.data[i];
            sumDiff += std::abs(a - b);
            sum += std::abs(b);
            if (b != 0.0) {
                maxRelative = std::max(maxRelative, std::abs(a - b) / std::abs(b));
            } else {
                EXPECT_EQ(a, 0.0) << name << " sample " << i;
            }
        }
        std::printf("[%s] incremental vs min-max emulation: rel L1 %.3g, max relative %.3g\n", name,
                    sumDiff / sum, maxRelative);
        EXPECT_LT(maxRelative, 2e-6) << name;

        // The iteration bound is the traversal's alone: incremental integration has none.
        MinmaxSettings bounded = s;
        bounded.maxIterations = 16;
        EXPECT_EQ(incremental(name, bounded).scatter.data, mine.data) << name;
    }
}

TEST(Incremental, ImageDoesNotDependOnTheThreadCount) {
    // Every pixel is computed by one task (its slice, or its fallback chunk) in a fixed order
    // whatever thread runs it: the images must be equal bit for bit, for more threads than
    // cores too.
    for (const char* name : {"grate spot facing", "grate point", "grate directional facing"}) {
        const vs::minmax::IncrementalImages one = incremental(name, smallSettings(), 1);
        for (const uint32_t threads : {2u, 3u, 8u}) {
            const vs::minmax::IncrementalImages many = incremental(name, smallSettings(), threads);
            EXPECT_EQ(many.scatter.data, one.scatter.data) << name << ", " << threads;
            EXPECT_EQ(many.transmittance.data, one.transmittance.data) << name << ", " << threads;
        }
    }
}

TEST(Incremental, ThinIsotropicMediumMatchesTheClosedForm) {
    // algorithm.md 3: sigma_t -> 0, isotropic, no occluders: L = sigma_s I0 gamma_end /
    // (4 pi D sin beta) in every pixel. The empty scene has the light on screen, so the
    // epipole's fallback pixels are checked too. sigma_t = 1e-9 leaves the extinction that the
    // closed form ignores at 1e-8 of the radiance.
    const std::string name = "empty";
    const vs::test::CpuFixture& f = cpuFixture(name);
    vs::scene::Scene scene = f.scene;
    scene.medium = vs::scene::Medium{glm::dvec3(1e-9), glm::dvec3(0.0), 0.0};
    const vs::minmax::EpipolarSetup setup =
        vs::minmax::makeEpipolarSetup(scene, kCpuFixtureWidth, kCpuFixtureHeight, smallSettings());
    const vs::minmax::ScatteringTables tables =
        vs::minmax::makeScatteringTables(scene, setup, smallSettings());
    vs::minmax::IncrementalStats stats;
    const vs::FloatImage image =
        vs::minmax::renderIncrementalCpu(scene, kCpuFixtureWidth, kCpuFixtureHeight, f.surfaces,
                                         f.map(), smallSettings(), 2, &stats)
            .scatter;
    EXPECT_GT(stats.marchedPixels, 0u);
    double worst = 0.0, worstMarched = 0.0;
    for (uint32_t y = 0; y < kCpuFixtureHeight; ++y) {
        for (uint32_t x = 0; x < kCpuFixtureWidth; ++x) {
            const glm::dvec3 v = vs::reference::cameraRayDirection(scene.camera, kCpuFixtureWidth,
                                                                   kCpuFixtureHeight, x, y);
            const double d = vs::reference::farPlaneDistance(scene.camera, v);
            const glm::dvec3 closed =
                vs::reference::thinMediumPointLight(scene, scene.camera.position, v, d);
            const bool marched =
                vs::minmax::rayMarched(setup, &tables, smallSettings(), glm::vec3(v), float(d));
            double& w = marched ? worstMarched : worst;
            for (uint32_t c = 0; c < 3; ++c) {
                w = std::max(w, std::abs(image.at(x, y, c) - closed[int(c)]) / closed[int(c)]);
            }
        }
    }
    std::printf(
        "[empty, sigma_t 1e-9] largest relative error against the closed form: traversed %.3g, "
        "marched %.3g\n",
        worst, worstMarched);
    // Traversed: float rounding of the tables and the blend (the kernel is constant, so the
    // rank-1 SVD and the linear partial column are exact); measured 3.5e-7, bound 4x that.
    // Fallback: the reference integrator's tolerance (measured 4e-8).
    EXPECT_LT(worst, 1.5e-6);
    EXPECT_LT(worstMarched, vs::minmax::kFallbackTolerance);
}

TEST(Incremental, RefusesBadInput) {
    const vs::test::CpuFixture& f = cpuFixture("point");
    const auto render = [&](const vs::minmax::ShadowMapView& map, const MinmaxSettings& s,
                            uint32_t threads) {
        (void)vs::minmax::renderIncrementalCpu(f.scene, 8, 6, f.surfaces, map, s, threads);
    };
    const auto message = [&](const vs::minmax::ShadowMapView& map, const MinmaxSettings& s,
                             uint32_t threads) -> std::string {
        try {
            render(map, s, threads);
        } catch (const vs::Error& e) {
            return e.what();
        }
        return "(no error)";
    };
    // Field-worded: the CLI turns "threads" into its --threads flag.
    EXPECT_NE(message(f.map(), smallSettings(), 0).find("threads = 0"), std::string::npos);
    EXPECT_NE(message(f.map(), smallSettings(), vs::minmax::kMaxCpuThreads + 1).find("threads = "),
              std::string::npos);
    MinmaxSettings bad = smallSettings();
    bad.slices = 5000;
    EXPECT_NE(message(f.map(), bad, 2).find("minmax.slices"), std::string::npos);
    vs::minmax::ShadowMapView truncated = f.map();
    truncated.texels = truncated.texels.subspan(1);
    EXPECT_NE(message(truncated, smallSettings(), 2).find("texels"), std::string::npos);
}

}  // namespace
