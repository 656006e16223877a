// The reference integrator against an independent quadrature (composite Simpson in long
// double, its own integrand written here from the definitions), against exact lit intervals,
// and its error estimate against the actual error.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "core/error.hpp"
#include "reference/light_model.hpp"
#include "reference/ray_integrator.hpp"
#include "reference/visibility.hpp"

namespace {

using LD = long double;
constexpr LD kPiL = 3.141592653589793238462643383279502884L;

struct V3 {
    LD x, y, z;
};
V3 sub(V3 a, V3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 add(V3 a, V3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V3 mul(V3 a, LD s) {
    return {a.x * s, a.y * s, a.z * s};
}
LD dot(V3 a, V3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 cross(V3 a, V3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 normalize(V3 a) {
    return mul(a, 1.0L / std::sqrt(dot(a, a)));
}
V3 toV3(const glm::dvec3& v) {
    return {v.x, v.y, v.z};
}

// Equation (1) without visibility, straight from the definitions, in long double.
struct IndependentIntegrand {
    const vs::scene::Scene& scene;
    V3 eye, dir;
    LD cosOuter = std::cos(LD(scene.light.outerConeAngle));
    LD cosInner = std::cos(LD(scene.light.innerConeAngle));
    LD tanOuter = std::tan(LD(scene.light.outerConeAngle));

    std::array<LD, 3> operator()(LD s) const {
        const vs::scene::Light& light = scene.light;
        const vs::scene::Medium& m = *scene.medium;
        const V3 x = add(eye, mul(dir, s));
        std::array<LD, 3> radiance{};
        V3 travel{};
        LD r = 0;
        if (light.type == vs::scene::LightType::Directional) {
            travel = normalize(toV3(light.direction));
            radiance = {LD(light.intensity.x), LD(light.intensity.y), LD(light.intensity.z)};
        } else {
            const V3 p = sub(x, toV3(light.position));
            r = std::sqrt(dot(p, p));
            travel = mul(p, 1.0L / r);
            LD falloff = 1;
            std::array<LD, 3> tex{1, 1, 1};
            if (light.type == vs::scene::LightType::Spot) {
                const V3 axis = normalize(toV3(light.direction));
                const LD cd = dot(axis, travel);
                const LD co = cosOuter;
                const LD scale = 1.0L / std::max(0.001L, cosInner - co);
                const LD t = std::clamp(cd * scale - co * scale, 0.0L, 1.0L);
                falloff = t * t;
                if (light.texture) {
                    tex = texture(axis, travel);
                }
            }
            for (int c = 0; c < 3; ++c) {
                radiance[c] = LD(light.intensity[c]) * falloff * tex[c] / (r * r);
            }
        }
        const LD cosTheta = -dot(travel, dir);
        const LD g = m.g;
        const LD base = 1 + g * g - 2 * g * cosTheta;
        const LD phase = (1 - g * g) / (4 * kPiL * base * std::sqrt(base));
        std::array<LD, 3> out{};
        for (int c = 0; c < 3; ++c) {
            const LD st = LD(m.sigmaS[c]) + LD(m.sigmaA[c]);
            out[c] = std::exp(-st * (s + r)) * LD(m.sigmaS[c]) * phase * radiance[c];
        }
        return out;
    }

    // The projector: frame (right, up, forward) with up made orthogonal to forward.
    std::array<LD, 3> texture(V3 forward, V3 w) const {
        const vs::scene::Texture& t = scene.textures[*scene.light.texture];
        V3 up = toV3(scene.light.up);
        up = normalize(sub(up, mul(forward, dot(up, forward))));
        const V3 right = cross(forward, up);
        const LD z = dot(w, forward);
        if (z <= 0) {
            return {0, 0, 0};
        }
        const LD u = 0.5L + 0.5L * dot(w, right) / z / tanOuter;
        const LD v = 0.5L - 0.5L * dot(w, up) / z / tanOuter;
        if (u < 0 || u > 1 || v < 0 || v > 1) {
            return {0, 0, 0};
        }
        const LD px = u * t.width - 0.5L;
        const LD py = v * t.height - 0.5L;
        const LD x0 = std::floor(px);
        const LD y0 = std::floor(py);
        const auto texel = [&](LD i, LD j, int c) {
            const LD ci = std::clamp(i, 0.0L, LD(t.width - 1));
            const LD cj = std::clamp(j, 0.0L, LD(t.height - 1));
            return LD(t.rgba[(size_t(cj) * t.width + size_t(ci)) * 4 + c]);
        };
        std::array<LD, 3> out{};
        for (int c = 0; c < 3; ++c) {
            const LD a = texel(x0, y0, c) * (1 - (px - x0)) + texel(x0 + 1, y0, c) * (px - x0);
            const LD b =
                texel(x0, y0 + 1, c) * (1 - (px - x0)) + texel(x0 + 1, y0 + 1, c) * (px - x0);
            out[c] = a * (1 - (py - y0)) + b * (py - y0);
        }
        return out;
    }
};

// Composite Simpson with n (even) panels over [a, b].
std::array<LD, 3> simpson(const IndependentIntegrand& f, LD a, LD b, int n) {
    const LD h = (b - a) / n;
    std::array<LD, 3> sum{};
    for (int i = 0; i <= n; ++i) {
        const LD w = (i == 0 || i == n) ? 1 : (i % 2 == 1 ? 4 : 2);
        const std::array<LD, 3> v = f(a + h * i);
        for (int c = 0; c < 3; ++c) {
            sum[c] += w * v[c];
        }
    }
    for (LD& s : sum) {
        s *= h / 3;
    }
    return sum;
}

vs::scene::Scene baseScene() {
    vs::scene::Scene scene;
    scene.source = "integrator test";
    vs::scene::Medium medium;
    medium.sigmaS = {0.02, 0.05, 0.1};
    medium.sigmaA = {0.03, 0.05, 0.1};
    scene.medium = medium;
    return scene;
}

vs::scene::Scene texturedSpotScene() {
    vs::scene::Scene scene = baseScene();
    scene.light.type = vs::scene::LightType::Spot;
    scene.light.position = {0.0, 4.0, 0.0};
    scene.light.direction = glm::normalize(glm::dvec3(0.2, -1.0, 0.1));
    scene.light.up = {0, 0, 1};
    scene.light.innerConeAngle = 0.25;
    scene.light.outerConeAngle = 0.5;
    scene.light.intensity = {20.0, 15.0, 10.0};
    scene.light.texture = 0;
    scene.medium->g = 0.6;
    vs::scene::Texture texture;
    texture.name = "4x3";
    texture.width = 4;
    texture.height = 3;
    for (uint32_t j = 0; j < 3; ++j) {
        for (uint32_t i = 0; i < 4; ++i) {
            texture.rgba.insert(texture.rgba.end(),
                                {0.2f + 0.2f * i, 1.0f - 0.3f * j, 0.5f + 0.1f * (i ^ j), 1.0f});
        }
    }
    scene.textures.push_back(texture);
    return scene;
}

struct Case {
    vs::scene::Scene scene;
    glm::dvec3 origin, dir;
    double distance;
};

std::vector<Case> simpsonCases() {
    std::vector<Case> cases;
    // A textured spot crossed by a ray below the light (through inner cone, kinks, texels).
    cases.push_back(
        {texturedSpotScene(), {-6.0, 0.5, 0.3}, glm::normalize(glm::dvec3(1, 0.05, 0)), 14.0});
    // A point light that the ray passes 0.05 from, backward-scattering medium.
    {
        vs::scene::Scene s = baseScene();
        s.light.position = {2.0, 0.05, 0.0};
        s.light.intensity = {1.0, 2.0, 3.0};
        s.medium->g = -0.3;
        cases.push_back({s, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 10.0});
    }
    // Strong forward scattering, ray nearly looking into a point light, dense blue.
    {
        vs::scene::Scene s = baseScene();
        s.medium->sigmaA = {0.1, 0.3, 0.9};
        s.light.position = {0.0, 0.5, -6.0};
        s.medium->g = 0.9;
        cases.push_back({s, {0.0, 0.0, 0.0}, glm::normalize(glm::dvec3(0.0, 0.03, -1.0)), 12.0});
    }
    return cases;
}

TEST(ReferenceIntegrator, MatchesLongDoubleSimpson) {
    int index = 0;
    for (const Case& c : simpsonCases()) {
        SCOPED_TRACE(::testing::Message() << "case " << index++);
        const vs::reference::RayIntegral ray = vs::reference::integrateRay(
            c.scene, c.origin, c.dir, c.distance, vs::reference::AlwaysLit{}, {});
        const IndependentIntegrand f{c.scene, toV3(c.origin), toV3(c.dir)};
        const std::array<LD, 3> reference = simpson(f, 0, c.distance, 1000000);
        for (int ch = 0; ch < 3; ++ch) {
            const double want = static_cast<double>(reference[ch]);
            const double rel = std::abs(ray.scatter[ch] - want) / want;
            EXPECT_LT(rel, 1e-6) << "channel " << ch << " got " << ray.scatter[ch] << " want "
                                 << want;
            // The estimate bounds the error (Simpson's own error is ~1e-12 here).
            EXPECT_GE(ray.errorEstimate[ch] + 1e-11 * want, std::abs(ray.scatter[ch] - want));
            EXPECT_LE(ray.errorEstimate[ch], 1e-6 * want);
        }
        EXPECT_TRUE(ray.converged);
    }
}

// Lit exactly on given intervals of one ray, answering point queries only (the integrator
// must sample and bisect) or also listing them (the integrator uses them as they are).
class IntervalVisibility final : public vs::reference::Visibility {
public:
    IntervalVisibility(glm::dvec3 origin, glm::dvec3 dir, std::vector<vs::reference::Interval> lit,
                       bool exact)
        : origin_(origin), dir_(dir), lit_(std::move(lit)), exact_(exact) {}
    bool lit(const glm::dvec3& p) const override {
        const double s = glm::dot(p - origin_, dir_);
        for (const auto& i : lit_) {
            if (s >= i.begin && s <= i.end) {
                return true;
            }
        }
        return false;
    }
    std::optional<std::vector<vs::reference::Interval>> litIntervals(const glm::dvec3&,
                                                                     const glm::dvec3&,
                                                                     double) const override {
        if (!exact_) {
            return std::nullopt;
        }
        return lit_;
    }

private:
    glm::dvec3 origin_, dir_;
    std::vector<vs::reference::Interval> lit_;
    bool exact_;
};

TEST(ReferenceIntegrator, SampledTransitionsMatchExactIntervals) {
    const vs::scene::Scene scene = texturedSpotScene();
    const glm::dvec3 origin(-6.0, 0.5, 0.3);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(1, 0.05, 0));
    const double d = 14.0;
    // Includes a lit stretch far shorter than a sampling step (d / 8192 = 14 / 2^13, exact in
    // binary, so the samples lie at k d / 8192) around one sample, one around the closest
    // approach, and ones that start at the eye and run to the end.
    const double step = d / 8192;
    const std::vector<vs::reference::Interval> intervals{{0.0, 2.3},
                                                         {2341 * step - 5e-7, 2341 * step + 5e-7},
                                                         {5.1, 6.9},
                                                         {7.31, 7.32},
                                                         {9.0, 14.0}};
    const IntervalVisibility sampled(origin, dir, intervals, false);
    const IntervalVisibility exact(origin, dir, intervals, true);
    const vs::reference::RayIntegral a =
        vs::reference::integrateRay(scene, origin, dir, d, sampled, {});
    const vs::reference::RayIntegral b =
        vs::reference::integrateRay(scene, origin, dir, d, exact, {});
    EXPECT_EQ(b.litIntervals, 5u);
    EXPECT_EQ(b.transitions, 0u);
    // Each interior end is a transition.
    EXPECT_EQ(a.litIntervals, 5u);
    EXPECT_EQ(a.transitions, 8u);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(a.scatter[c] / b.scatter[c], 1.0, 1e-6);
        EXPECT_LE(std::abs(a.scatter[c] - b.scatter[c]), a.errorEstimate[c] + b.errorEstimate[c]);
    }
    // The same total as the sum of the pieces integrated one by one.
    glm::dvec3 sum(0.0);
    for (const auto& i : intervals) {
        const IntervalVisibility one(origin, dir, {i}, true);
        sum += vs::reference::integrateRay(scene, origin, dir, d, one, {}).scatter;
    }
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(sum[c] / b.scatter[c], 1.0, 2e-6);
    }
}

TEST(ReferenceIntegrator, ErrorEstimateBoundsActualError) {
    // Loose tolerances, so that the error is visible; the tight run is the truth.
    vs::reference::IntegratorOptions loose;
    loose.relativeTolerance = 1e-3;
    loose.transitionTolerance = 1e-3;
    loose.minVisibilitySamples = 64;
    loose.maxVisibilitySamples = 64;
    vs::reference::IntegratorOptions tight;
    tight.relativeTolerance = 1e-13;
    int visibleErrors = 0;
    for (const Case& c : simpsonCases()) {
        const std::vector<vs::reference::Interval> intervals{{0.7, 3.3}, {4.9, c.distance - 0.2}};
        const IntervalVisibility sampled(c.origin, c.dir, intervals, false);
        const IntervalVisibility exact(c.origin, c.dir, intervals, true);
        const auto coarse =
            vs::reference::integrateRay(c.scene, c.origin, c.dir, c.distance, sampled, loose);
        const auto fine =
            vs::reference::integrateRay(c.scene, c.origin, c.dir, c.distance, exact, tight);
        const auto smooth =
            vs::reference::integrateRay(c.scene, c.origin, c.dir, c.distance, exact, loose);
        for (int ch = 0; ch < 3; ++ch) {
            const double actual = std::abs(coarse.scatter[ch] - fine.scatter[ch]);
            EXPECT_GE(coarse.errorEstimate[ch], actual) << ch;
            EXPECT_GE(smooth.errorEstimate[ch], std::abs(smooth.scatter[ch] - fine.scatter[ch]));
            visibleErrors += actual > 1e-9 * fine.scatter[ch] ? 1 : 0;
        }
    }
    EXPECT_GT(visibleErrors, 0);  // the test did exercise a non-trivial error
}

TEST(ReferenceIntegrator, EdgeCases) {
    const vs::scene::Scene scene = texturedSpotScene();
    const vs::reference::AlwaysLit lit;
    // Zero length: nothing scattered, everything transmitted.
    const auto empty = vs::reference::integrateRay(scene, {0, 0, 0}, {1, 0, 0}, 0.0, lit, {});
    EXPECT_EQ(empty.scatter, glm::dvec3(0.0));
    EXPECT_EQ(empty.transmittance, glm::dvec3(1.0));
    // No medium: transmittance 1, no scattering.
    vs::scene::Scene clear = scene;
    clear.medium.reset();
    const auto none = vs::reference::integrateRay(clear, {-6, 0.5, 0.3}, {1, 0, 0}, 14.0, lit, {});
    EXPECT_EQ(none.scatter, glm::dvec3(0.0));
    EXPECT_EQ(none.transmittance, glm::dvec3(1.0));
    // A ray entirely outside the cone: exactly 0.
    const auto outside = vs::reference::integrateRay(scene, {0, 10, 0}, {1, 0, 0}, 5.0, lit, {});
    EXPECT_EQ(outside.scatter, glm::dvec3(0.0));
    // Dense medium: underflows to 0 cleanly, never NaN.
    vs::scene::Scene dense = scene;
    dense.medium->sigmaA = glm::dvec3(500.0);
    const auto thick = vs::reference::integrateRay(dense, {-6, 0.5, 0.3}, {1, 0, 0}, 14.0, lit, {});
    for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(std::isfinite(thick.scatter[c]));
        EXPECT_GE(thick.scatter[c], 0.0);
        EXPECT_EQ(thick.transmittance[c], 0.0);
    }
    EXPECT_THROW(vs::reference::integrateRay(scene, {0, 0, 0}, {0, 0, 0}, 1.0, lit, {}), vs::Error);
    EXPECT_THROW(vs::reference::integrateRay(scene, {0, 0, 0}, {1, 0, 0}, -1.0, lit, {}),
                 vs::Error);
}

}  // namespace
