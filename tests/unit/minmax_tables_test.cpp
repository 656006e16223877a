// The scattering tables: the SVD residual and how it falls with the number of terms, rank 1
// for a constant kernel thanks to the clamped fill, and the tables' prefix sums against
// accurate integrals of the kernel (algorithm.md section 5's numbers).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "minmax/epipolar_setup.hpp"
#include "minmax/scattering_tables.hpp"
#include "support/test_scenes.hpp"

namespace {

using vs::minmax::MinmaxSettings;
using vs::minmax::ScatteringTables;

vs::scene::Scene pointScene(double g, glm::dvec3 sigmaS = glm::dvec3(0.2),
                            glm::dvec3 sigmaA = glm::dvec3(0.05)) {
    vs::scene::Scene s = vs::test::occluderScene(vs::scene::LightType::Point);
    s.medium = vs::scene::Medium{sigmaS, sigmaA, g};
    return s;
}

// The same with the camera turned towards the light: the epipole is on screen, so the
// tables cover beta from epipoleAngle up, where the forward peak of the phase function is.
vs::scene::Scene facingScene(double g) {
    vs::scene::Scene s = pointScene(g);
    vs::test::aimCamera(s.camera,
                        s.light.position - s.camera.position + glm::dvec3(0.0, 0.0, -0.5));
    return s;
}

// integral_0^gamma of the kernel at each gamma of `gammas` (sorted), by 5-point
// Gauss-Legendre on 64 panels between consecutive points.
std::vector<glm::dvec3> exactPrefix(const vs::scene::Scene& scene, double lightDistance,
                                    double beta, const std::vector<double>& gammas) {
    static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                0.9061798459386640};
    static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                0.4786286704993665, 0.2369268850561891};
    std::vector<glm::dvec3> out;
    glm::dvec3 sum(0.0);
    double a = 0.0;
    for (const double b : gammas) {
        const int panels = 64;
        const double hh = (b - a) / panels;
        for (int p = 0; p < panels; ++p) {
            const double mid = a + (p + 0.5) * hh;
            for (int k = 0; k < 5; ++k) {
                sum +=
                    0.5 * hh * w[k] *
                    vs::minmax::scatteringKernel(scene, lightDistance, beta, mid + 0.5 * hh * x[k]);
            }
        }
        out.push_back(sum);
        a = b;
    }
    return out;
}

// Relative L1 of the tables' prefix integrals over the valid domain (beta in the table range,
// gamma < min(gammaMax, pi - beta)).
double prefixError(const vs::scene::Scene& scene, const vs::minmax::EpipolarSetup& setup,
                   const ScatteringTables& t) {
    double err = 0.0, total = 0.0;
    const int nb = 31, ng = 40;
    for (int i = 0; i < nb; ++i) {
        const double beta = t.betaStart + (t.betaEnd - t.betaStart) * (i + 0.5) / nb;
        const double top = std::min(t.gammaMax, vs::minmax::kPiD - beta);
        std::vector<double> gammas;
        for (int j = 1; j <= ng; ++j) {
            gammas.push_back(top * j / ng * 0.999);
        }
        const std::vector<glm::dvec3> exact = exactPrefix(scene, setup.lightDistance, beta, gammas);
        for (int j = 0; j < ng; ++j) {
            const glm::dvec3 approx = vs::minmax::tableIntegral(t, beta, gammas[j]);
            for (int c = 0; c < 3; ++c) {
                err += std::abs(approx[c] - exact[j][c]);
                total += std::abs(exact[j][c]);
            }
        }
    }
    return err / total;
}

TEST(MinmaxTables, ResidualFallsWithTerms) {
    const vs::scene::Scene scene = pointScene(0.3);
    const auto setup = vs::minmax::makeEpipolarSetup(scene, 96, 72, MinmaxSettings{});
    double last = 2.0;
    for (const uint32_t n : {1u, 2u, 4u, 8u}) {
        MinmaxSettings s;
        s.terms = n;
        const ScatteringTables t = vs::minmax::makeScatteringTables(scene, setup, s);
        EXPECT_EQ(t.terms, n);
        EXPECT_EQ(t.gridBeta, 64u);
        EXPECT_LT(t.maxResidual, last) << n;
        EXPECT_DOUBLE_EQ(t.maxResidual, vs::minmax::relativeResidual(t.singularValues[0], n));
        std::printf("terms %u: residual %.3e\n", n, t.maxResidual);
        last = t.maxResidual;
    }
    EXPECT_LT(last, 1e-3);
}

TEST(MinmaxTables, ConstantKernelIsRankOneWithTheClampedFill) {
    // sigma_t = 0, g = 0: the kernel is 1 / (4 pi) wherever it is defined.
    vs::minmax::KernelGrid grid;
    grid.betaStart = 0.1;
    grid.betaEnd = 2.5;
    grid.gammaMax = 2.9;
    const std::vector<double> clamped = vs::minmax::kernelSingularValues(grid);
    EXPECT_LT(vs::minmax::relativeResidual(clamped, 1), 1e-12);
    grid.reach = 4.0;
    EXPECT_LT(vs::minmax::relativeResidual(vs::minmax::kernelSingularValues(grid), 1), 1e-12);
    grid.reach = std::numeric_limits<double>::infinity();
    grid.clampedFill = false;
    const std::vector<double> zeros = vs::minmax::kernelSingularValues(grid);
    EXPECT_GT(vs::minmax::relativeResidual(zeros, 1), 1e-2);
    EXPECT_GT(vs::minmax::relativeResidual(zeros, 4), 1e-3);
    // Through the table builder: a medium that only scatters a vanishing amount.
    vs::scene::Scene scene = pointScene(0.0, glm::dvec3(1e-20), glm::dvec3(0.0));
    const auto setup = vs::minmax::makeEpipolarSetup(scene, 96, 72, MinmaxSettings{});
    MinmaxSettings s;
    s.terms = 1;
    EXPECT_LT(vs::minmax::makeScatteringTables(scene, setup, s).maxResidual, 1e-10);
}

TEST(MinmaxTables, TermsFromTheErrorTarget) {
    const vs::scene::Scene scene = pointScene(0.6, glm::dvec3(0.3), glm::dvec3(0.2));
    const auto setup = vs::minmax::makeEpipolarSetup(scene, 96, 72, MinmaxSettings{});
    MinmaxSettings s;
    s.terms = 0;
    s.errorTarget = 1e-3;
    const ScatteringTables t = vs::minmax::makeScatteringTables(scene, setup, s);
    EXPECT_EQ(t.gridBeta, 128u);  // |g| in (0.5, 0.8]
    EXPECT_LE(t.maxResidual, 1e-3);
    ASSERT_GT(t.terms, 1u);
    EXPECT_GT(vs::minmax::relativeResidual(t.singularValues[0], t.terms - 1), 1e-3);
}

TEST(MinmaxTables, PrefixSumsReproduceTheKernelIntegral) {
    for (const bool facing : {false, true}) {
        for (const double g : {0.0, 0.3, 0.5}) {
            const vs::scene::Scene scene = facing ? facingScene(g) : pointScene(g);
            MinmaxSettings s;
            s.columns = 256;
            const auto setup = vs::minmax::makeEpipolarSetup(scene, 96, 72, s);
            EXPECT_EQ(setup.epipoleOnScreen, facing);
            const ScatteringTables t = vs::minmax::makeScatteringTables(scene, setup, s);
            const double e = prefixError(scene, setup, t);
            std::printf("%s g %.1f, 64x64, N 4: beta [%.3f, %.3f], prefix error %.4f%%\n",
                        facing ? "epipole on screen" : "off screen", g, t.betaStart, t.betaEnd,
                        100 * e);
            EXPECT_LT(e, 3e-3) << g;
        }
    }
}

TEST(MinmaxTables, StrongForwardScatteringNeedsTheLargerGrid) {
    const vs::scene::Scene scene = facingScene(0.9);
    MinmaxSettings s;
    s.columns = 512;
    s.terms = 8;
    const auto setup = vs::minmax::makeEpipolarSetup(scene, 96, 72, s);
    const ScatteringTables automatic = vs::minmax::makeScatteringTables(scene, setup, s);
    EXPECT_EQ(automatic.gridBeta, 256u);
    s.gridBeta = s.gridGamma = 64;
    const ScatteringTables small = vs::minmax::makeScatteringTables(scene, setup, s);
    const double eAuto = prefixError(scene, setup, automatic);
    const double eSmall = prefixError(scene, setup, small);
    std::printf("g 0.9, N 8: 64x64 %.3f%%, 256x256 %.3f%%\n", 100 * eSmall, 100 * eAuto);
    EXPECT_LT(eAuto, 1e-2);
    EXPECT_LT(eAuto, eSmall);
}

TEST(MinmaxTables, ChannelsWithTheirOwnExtinction) {
    const vs::scene::Scene scene =
        pointScene(0.3, glm::dvec3(0.1, 0.2, 0.4), glm::dvec3(0.0, 0.3, 0.6));
    MinmaxSettings s;
    s.columns = 256;
    const auto setup = vs::minmax::makeEpipolarSetup(scene, 96, 72, s);
    const ScatteringTables t = vs::minmax::makeScatteringTables(scene, setup, s);
    // Each channel has its own SVD.
    EXPECT_NE(t.residual.x, t.residual.z);
    EXPECT_NE(t.singularValues[0], t.singularValues[1]);
    EXPECT_LT(prefixError(scene, setup, t), 3e-3);
}

TEST(MinmaxTables, TexturedPrefixWithUnitTEqualsThePlainTable) {
    const vs::scene::Scene scene = pointScene(0.3);
    MinmaxSettings s;
    s.columns = 100;
    s.slices = 3;
    const auto setup = vs::minmax::makeEpipolarSetup(scene, 96, 72, s);
    const ScatteringTables t = vs::minmax::makeScatteringTables(scene, setup, s);
    std::vector<float> ones(size_t{4} * s.columns * s.slices, 1.0f);
    const vs::minmax::TexturedPrefix p = vs::minmax::makeTexturedPrefix(t, ones, s.slices);
    for (uint32_t i = 0; i < t.terms; ++i) {
        for (uint32_t r = 0; r < s.slices; ++r) {
            for (const float x : {0.0f, 0.5f, 17.25f, 99.9f, 100.0f}) {
                const glm::vec3 a = vs::minmax::lookupP(t, i, x);
                const glm::vec3 b = vs::minmax::lookupP(p, i, r, x);
                for (int c = 0; c < 3; ++c) {
                    EXPECT_NEAR(a[c], b[c], 1e-6f * (1.0f + std::abs(a[c])));
                }
            }
        }
    }
}

}  // namespace
