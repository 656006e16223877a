// The reference integrator against the closed forms of algorithm.md (sections 2, 3, 7) and the
// epipolar identities they rest on.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference/closed_form.hpp"
#include "reference/light_model.hpp"
#include "reference/ray_integrator.hpp"
#include "reference/visibility.hpp"

namespace {

using vs::reference::kPi;

glm::dvec3 randomUnit(std::mt19937_64& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    return glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
}

glm::dvec3 randomPoint(std::mt19937_64& rng, double half) {
    std::uniform_real_distribution<double> u(-half, half);
    return {u(rng), u(rng), u(rng)};
}

double maxRelative(const glm::dvec3& got, const glm::dvec3& want) {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::abs(got[c] - want[c]) / std::abs(want[c]));
    }
    return worst;
}

vs::scene::Scene pointLightScene(const glm::dvec3& position, double sigmaS, double sigmaA) {
    vs::scene::Scene scene;
    scene.source = "closed form test";
    scene.light.type = vs::scene::LightType::Point;
    scene.light.position = position;
    scene.light.intensity = {1.0, 2.5, 0.25};
    vs::scene::Medium medium;
    medium.sigmaS = glm::dvec3(sigmaS, 0.5 * sigmaS, 2.0 * sigmaS);
    medium.sigmaA = glm::dvec3(sigmaA);
    scene.medium = medium;
    return scene;
}

TEST(ReferenceClosedForm, ThinMediumPointLightMatchesIntegrator) {
    // sigma_t ~ 1e-9: exp(-sigma_t (s + r)) differs from 1 by < 1e-7 over these distances.
    const vs::scene::Scene scene = pointLightScene({1.0, 2.0, -3.0}, 0.4e-9, 0.1e-9);
    const vs::reference::AlwaysLit lit;
    const vs::reference::RayIntegrator integrator(scene, {});
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> length(0.01, 40.0);
    double worst = 0.0;
    for (int i = 0; i < 500; ++i) {
        const glm::dvec3 origin = randomPoint(rng, 6.0);
        const glm::dvec3 dir = randomUnit(rng);
        const double d = length(rng);
        const vs::reference::RayIntegral ray = integrator.integrate(origin, dir, d, lit);
        const glm::dvec3 closed = vs::reference::thinMediumPointLight(scene, origin, dir, d);
        worst = std::max(worst, maxRelative(ray.scatter, closed));
        ASSERT_TRUE(ray.converged);
        EXPECT_EQ(ray.litIntervals, 1u);
    }
    EXPECT_LT(worst, 1e-6);
    RecordProperty("worstRelativeError", std::to_string(worst));
}

TEST(ReferenceClosedForm, ThinMediumNearlyThroughTheLight) {
    // Rays passing 1e-3 .. 1e-9 of D from the light, and straight away from it: the
    // integrand peaks like 1 / r^2 (the phi substitution must absorb it).
    const glm::dvec3 lightPos(0.0, 0.0, -5.0);
    const vs::scene::Scene scene = pointLightScene(lightPos, 1e-9, 0.0);
    const vs::reference::AlwaysLit lit;
    const vs::reference::RayIntegrator integrator(scene, {});
    for (const double offset : {1e-3, 1e-6, 1e-9}) {
        const glm::dvec3 dir = glm::normalize(glm::dvec3(offset, 0.0, -1.0));
        for (const double d : {2.0, 5.0, 20.0}) {
            const vs::reference::RayIntegral ray = integrator.integrate({0, 0, 0}, dir, d, lit);
            const glm::dvec3 closed = vs::reference::thinMediumPointLight(scene, {0, 0, 0}, dir, d);
            EXPECT_LT(maxRelative(ray.scatter, closed), 1e-6) << offset << " " << d;
        }
    }
    // Looking away from the light (beta = pi): the closed form's limit d / (D (D + d)).
    const vs::reference::RayIntegral away = integrator.integrate({0, 0, 0}, {0, 0, 1}, 3.0, lit);
    const double expected = 1e-9 * 1.0 * 3.0 / (5.0 * 8.0) / (4.0 * kPi);
    EXPECT_NEAR(away.scatter.x / expected, 1.0, 1e-6);
    EXPECT_NEAR(vs::reference::thinMediumPointLight(scene, {0, 0, 0}, {0, 0, 1}, 3.0).x / expected,
                1.0, 1e-12);
}

TEST(ReferenceClosedForm, SubtendedAngleLimits) {
    // beta -> 0 with d < D: gamma_end / (D sin beta) -> d / (D (D - d)).
    EXPECT_NEAR(vs::reference::subtendedAngleOverHeight(5.0, 1.0, 0.0, 2.0), 2.0 / (5.0 * 3.0),
                1e-15);
    EXPECT_NEAR(vs::reference::subtendedAngleOverHeight(5.0, std::cos(1e-7), std::sin(1e-7), 2.0),
                2.0 / (5.0 * 3.0), 1e-12);
    // The series branch and atan2 agree where both are accurate.
    const double b = 2e-4;
    const double series =
        vs::reference::subtendedAngleOverHeight(5.0, std::cos(b), std::sin(b), 2.0);
    const double direct =
        std::atan2(2.0 * std::sin(b), 5.0 - 2.0 * std::cos(b)) / (5.0 * std::sin(b));
    EXPECT_NEAR(series / direct, 1.0, 1e-12);
    // Through the light: divergent.
    EXPECT_TRUE(std::isinf(vs::reference::subtendedAngleOverHeight(5.0, 1.0, 0.0, 6.0)));
    // Beyond the light, beta = pi / 2: gamma_end -> pi / 2 as d -> infinity.
    EXPECT_NEAR(vs::reference::subtendedAngle(1.0, 0.0, 1.0, 1e12), kPi / 2, 1e-11);
}

TEST(ReferenceClosedForm, PhaseAngleIsBetaPlusGamma) {
    // For P = E + s v: theta (between the light's travel at P and the way back to the eye)
    // equals beta (at the eye, between v and the light) plus gamma (at the light, between
    // the light ray to P and the direction back to the eye); and the law-of-sines distances.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> along(0.0, 30.0);
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i) {
        const glm::dvec3 eye = randomPoint(rng, 10.0);
        const glm::dvec3 light = randomPoint(rng, 10.0);
        const glm::dvec3 v = randomUnit(rng);
        const double s = along(rng);
        const glm::dvec3 p = eye + s * v;
        const double big = glm::length(light - eye);
        const glm::dvec3 l = (light - eye) / big;
        const double beta = std::atan2(glm::length(glm::cross(l, v)), glm::dot(l, v));
        const glm::dvec3 toP = p - light;
        const glm::dvec3 toEye = eye - light;
        const double gamma = std::atan2(glm::length(glm::cross(toP, toEye)), glm::dot(toP, toEye));
        const glm::dvec3 travel = glm::normalize(toP);
        const double cosTheta = vs::reference::scatteringCosine(travel, v);
        const double theta = std::acos(std::clamp(cosTheta, -1.0, 1.0));
        // acos loses digits near 0 and pi; compare cosines there instead.
        worst = std::max(worst, std::abs(cosTheta - std::cos(beta + gamma)));
        if (std::abs(cosTheta) < 0.99) {
            EXPECT_NEAR(theta, beta + gamma, 1e-9);
        }
        const vs::reference::EpipolarPoint e = vs::reference::epipolarPoint(big, beta, gamma);
        if (std::sin(beta + gamma) > 1e-3) {
            EXPECT_NEAR(e.eyeDistance, s, 1e-8 * (1.0 + s));
            EXPECT_NEAR(e.lightDistance, glm::length(toP), 1e-8 * (1.0 + s));
        }
        EXPECT_NEAR(vs::reference::subtendedAngle(big, std::cos(beta), std::sin(beta), s), gamma,
                    1e-9);
    }
    EXPECT_LT(worst, 1e-12);
}

vs::scene::Scene directionalScene(const glm::dvec3& direction, double sigmaT, double g) {
    vs::scene::Scene scene;
    scene.source = "directional test";
    scene.light.type = vs::scene::LightType::Directional;
    scene.light.direction = direction;
    scene.light.intensity = {3.0, 1.0, 0.5};
    vs::scene::Medium medium;
    medium.sigmaS = glm::dvec3(0.5 * sigmaT, 0.25 * sigmaT, 0.75 * sigmaT);
    medium.sigmaA = glm::dvec3(sigmaT) - medium.sigmaS;
    medium.g = g;
    scene.medium = medium;
    return scene;
}

TEST(ReferenceClosedForm, DirectionalFullyLitMatchesIntegrator) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> length(0.01, 100.0);
    const vs::reference::AlwaysLit lit;
    for (const double sigmaT : {0.2, 3.0, 1e-12}) {
        const vs::scene::Scene scene = directionalScene(randomUnit(rng), sigmaT, 0.7);
        const vs::reference::RayIntegrator integrator(scene, {});
        for (int i = 0; i < 50; ++i) {
            const glm::dvec3 dir = randomUnit(rng);
            const double d = length(rng);
            const vs::reference::RayIntegral ray = integrator.integrate({1, 2, 3}, dir, d, lit);
            const glm::dvec3 closed = vs::reference::directionalFullyLit(scene, dir, d);
            EXPECT_LT(maxRelative(ray.scatter, closed), 1e-9) << sigmaT;
            EXPECT_LE(glm::length(ray.scatter - closed),
                      glm::length(ray.errorEstimate) + 1e-15 * glm::length(closed));
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(ray.transmittance[c], std::exp(-sigmaT * d), 1e-15);
            }
        }
    }
}

TEST(ReferenceClosedForm, DirectionalThinMediumKeepsItsDigits) {
    // sigma_t d = 1e-11: the naive (1 - exp(-x)) / sigma_t keeps only ~5 digits.
    const vs::scene::Scene scene = directionalScene({0, -1, 0}, 1e-12, 0.0);
    const double d = 10.0;
    const glm::dvec3 got = vs::reference::directionalFullyLit(scene, {1, 0, 0}, d);
    const glm::dvec3 sigmaS = scene.medium->sigmaS;
    for (int c = 0; c < 3; ++c) {
        const double expected =
            sigmaS[c] * scene.light.intensity[c] / (4 * kPi) * d * (1.0 - 0.5 * 1e-12 * d);
        EXPECT_NEAR(got[c] / expected, 1.0, 1e-14);
    }
    // sigma_t = 0 exactly: the limit.
    vs::scene::Scene clear = scene;
    clear.medium->sigmaS = glm::dvec3(0.0);
    clear.medium->sigmaA = glm::dvec3(0.0);
    EXPECT_EQ(vs::reference::directionalFullyLit(clear, {1, 0, 0}, d), glm::dvec3(0.0));
}

}  // namespace
