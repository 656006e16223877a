// Visibility for the reference: the triangle BVH, exact geometric lit intervals against a known
// occluder and against point queries, the traced shadow map's layout, and the shadow-map
// visibility against exact geometry.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "reference/cpu_shadow_map.hpp"
#include "reference/geometric_visibility.hpp"
#include "reference/lit_intervals.hpp"
#include "reference/ray_integrator.hpp"
#include "reference/triangle_bvh.hpp"
#include "reference/visibility.hpp"
#include "scene/light_projection.hpp"

namespace {

using vs::reference::Interval;
using vs::reference::Triangle;
constexpr double kInf = std::numeric_limits<double>::infinity();

glm::dvec3 randomUnit(std::mt19937_64& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    return glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
}

glm::dvec3 randomPoint(std::mt19937_64& rng, double half) {
    std::uniform_real_distribution<double> u(-half, half);
    return {u(rng), u(rng), u(rng)};
}

std::vector<Triangle> randomTriangles(std::mt19937_64& rng, int count, double half, double size) {
    std::vector<Triangle> out;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 c = randomPoint(rng, half);
        out.push_back(
            {c + randomPoint(rng, size), c + randomPoint(rng, size), c + randomPoint(rng, size)});
    }
    return out;
}

// The square |x| <= 1, |z| <= 1 at height y, as two triangles.
std::vector<Triangle> quadAt(double y) {
    const glm::dvec3 a(-1, y, -1), b(1, y, -1), c(1, y, 1), d(-1, y, 1);
    return {{a, b, c}, {a, c, d}};
}

TEST(ReferenceBvh, HitsMatchBruteForce) {
    std::mt19937_64 rng(5);
    const std::vector<Triangle> triangles = randomTriangles(rng, 300, 5.0, 1.0);
    const vs::reference::TriangleBvh bvh(triangles);
    for (int i = 0; i < 500; ++i) {
        const glm::dvec3 o = randomPoint(rng, 8.0);
        const glm::dvec3 d = randomUnit(rng);
        std::optional<double> best;
        int count = 0;
        for (const Triangle& t : triangles) {
            const auto hit = vs::reference::intersectTriangle(t, o, d);
            if (hit && *hit >= 0.0 && *hit <= 20.0) {
                best = best ? std::min(*best, *hit) : *hit;
                ++count;
            }
        }
        const auto got = bvh.closestHit(o, d, 0.0, 20.0);
        ASSERT_EQ(got.has_value(), best.has_value());
        if (best) {
            EXPECT_EQ(*got, *best);
        }
        EXPECT_EQ(bvh.anyHit(o, d, 0.0, 20.0), best.has_value());
        EXPECT_EQ(static_cast<int>(bvh.allHits(o, d, 0.0, 20.0).size()), count);
    }
}

vs::scene::Light pointLight(const glm::dvec3& position) {
    vs::scene::Light light;
    light.type = vs::scene::LightType::Point;
    light.position = position;
    return light;
}

vs::scene::Light directionalLight(const glm::dvec3& direction) {
    vs::scene::Light light;
    light.type = vs::scene::LightType::Directional;
    light.direction = glm::normalize(direction);
    return light;
}

void expectIntervals(const std::vector<Interval>& got, const std::vector<Interval>& want,
                     double tol) {
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < got.size(); ++i) {
        EXPECT_NEAR(got[i].begin, want[i].begin, tol) << i;
        EXPECT_NEAR(got[i].end, want[i].end, tol) << i;
    }
}

TEST(ReferenceVisibility, QuadOccluderGivesTheExpectedLitIntervals) {
    auto bvh = std::make_shared<const vs::reference::TriangleBvh>(quadAt(3.0));
    const glm::dvec3 origin(-10, 0, 0);
    const glm::dvec3 dir(1, 0, 0);
    // Point light above the quad's centre at height 5: (x, 0, 0) is shadowed where the segment
    // to the light crosses y = 3 inside the quad, at x' = 0.4 x: |x| <= 2.5, s in [7.5, 12.5].
    const vs::reference::GeometricVisibility point(pointLight({0, 5, 0}), bvh);
    expectIntervals(*point.litIntervals(origin, dir, 20.0), {{0, 7.5}, {12.5, 20}}, 1e-12);
    EXPECT_TRUE(point.lit(origin + 7.49 * dir));
    EXPECT_FALSE(point.lit(origin + 7.51 * dir));
    EXPECT_FALSE(point.lit(origin + 12.49 * dir));
    EXPECT_TRUE(point.lit(origin + 12.51 * dir));
    // A ray that ends inside the shadow.
    expectIntervals(*point.litIntervals(origin, dir, 10.0), {{0, 7.5}}, 1e-12);
    // Sun straight down: the shadow is the quad itself, s in [9, 11].
    const vs::reference::GeometricVisibility sun(directionalLight({0, -1, 0}), bvh);
    expectIntervals(*sun.litIntervals(origin, dir, 20.0), {{0, 9}, {11, 20}}, 1e-12);
    // Slanted sun along (1, -1, 0): the point (x, 0, 0) looks back along (-1, 1, 0) and meets
    // y = 3 at x - 3: shadowed for x in [2, 4].
    const vs::reference::GeometricVisibility slanted(directionalLight({1, -1, 0}), bvh);
    expectIntervals(*slanted.litIntervals(origin, dir, 20.0), {{0, 12}, {14, 20}}, 1e-12);
    // A light below the quad sees the whole ray; one above but beyond the ray's end too.
    const vs::reference::GeometricVisibility below(pointLight({0, 2, 0}), bvh);
    expectIntervals(*below.litIntervals(origin, dir, 20.0), {{0, 20}}, 0.0);

    // The sampling search finds the same transitions through point queries alone.
    vs::reference::LitSearchOptions search;
    search.minSamples = 1000;
    search.maxSamples = 1000;
    const vs::reference::LitSearch found =
        vs::reference::searchLitIntervals(point, origin, dir, 20.0, glm::dvec3(0, 5, 0), search);
    expectIntervals(found.lit, {{0, 7.5}, {12.5, 20}}, 1e-8);
    ASSERT_EQ(found.brackets.size(), 2u);
    EXPECT_LE(found.brackets[0].end - found.brackets[0].begin, 1e-9);
}

TEST(ReferenceVisibility, RayThroughThePointLightUsesTheLine) {
    // Eye, light and occluder on one line: the epipolar plane is undefined.
    auto bvh = std::make_shared<const vs::reference::TriangleBvh>(quadAt(3.0));
    const vs::reference::GeometricVisibility point(pointLight({0, 5, 0}), bvh);
    // From below, looking up through the quad at the light: shadowed below y = 3.
    expectIntervals(*point.litIntervals({0, 0, 0}, {0, 1, 0}, 8.0), {{3, 8}}, 1e-12);
    const vs::reference::GeometricVisibility sunUp(directionalLight({0, -1, 0}), bvh);
    expectIntervals(*sunUp.litIntervals({0, 0, 0}, {0, 1, 0}, 8.0), {{3, 8}}, 1e-12);
    expectIntervals(*sunUp.litIntervals({0, 6, 0}, {0, -1, 0}, 6.0), {{0, 3}}, 1e-12);
}

TEST(ReferenceVisibility, ExactIntervalsAgreeWithPointQueries) {
    std::mt19937_64 rng(9);
    auto bvh =
        std::make_shared<const vs::reference::TriangleBvh>(randomTriangles(rng, 60, 4.0, 1.5));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int shadowed = 0;
    int lit = 0;
    for (const vs::scene::Light& light : {pointLight({0.5, 6.0, -0.5}), pointLight({0.0, 0.3, 0.2}),
                                          directionalLight({0.3, -1, 0.2})}) {
        const vs::reference::GeometricVisibility vis(light, bvh);
        for (int r = 0; r < 60; ++r) {
            const glm::dvec3 o = randomPoint(rng, 6.0);
            const glm::dvec3 d = randomUnit(rng);
            const double len = 12.0;
            const std::vector<Interval> intervals = *vis.litIntervals(o, d, len);
            for (int k = 0; k < 100; ++k) {
                const double s = len * unit(rng);
                bool inside = false;
                double nearest = kInf;
                for (const Interval& i : intervals) {
                    inside = inside || (s >= i.begin && s <= i.end);
                    nearest = std::min({nearest, std::abs(s - i.begin), std::abs(s - i.end)});
                }
                if (nearest < 1e-7) {
                    continue;  // too close to a boundary to call
                }
                ASSERT_EQ(vis.lit(o + s * d), inside) << "ray " << r << " s " << s;
                (inside ? lit : shadowed) += 1;
            }
        }
    }
    EXPECT_GT(shadowed, 500);  // the scene does cast shadows on these rays
    EXPECT_GT(lit, 500);
}

TEST(ReferenceShadowMap, TexelRaysRoundTripThroughTheMapLayout) {
    vs::scene::Scene scene;
    scene.source = "layout test";
    scene.bounds = {{-2, -2, -2}, {2, 2, 2}, false};
    for (const vs::scene::LightType type : {vs::scene::LightType::Point, vs::scene::LightType::Spot,
                                            vs::scene::LightType::Directional}) {
        scene.light.type = type;
        scene.light.position = {0.3, 5.0, -0.2};
        scene.light.direction = glm::normalize(glm::dvec3(0.1, -1.0, 0.2));
        scene.light.outerConeAngle = 0.6;
        const vs::scene::LightProjection p = vs::scene::makeLightProjection(scene);
        const uint32_t n = 16;
        for (uint32_t face = 0; face < p.faces; ++face) {
            for (uint32_t j = 0; j < n; j += 3) {
                for (uint32_t i = 0; i < n; i += 5) {
                    const vs::reference::TexelRay ray =
                        vs::reference::shadowTexelRay(p, n, face, i, j);
                    const glm::dvec3 x = ray.origin + 1.7 * ray.direction;
                    const vs::scene::ShadowLookup look = vs::scene::projectToShadowMap(p, n, x);
                    ASSERT_TRUE(look.valid);
                    EXPECT_EQ(look.face, face);
                    EXPECT_NEAR(look.texel.x, i + 0.5, 1e-9);
                    EXPECT_NEAR(look.texel.y, j + 0.5, 1e-9);
                    EXPECT_NEAR(look.distance, 1.7, 1e-9);
                }
            }
        }
    }
}

// A floor with a square occluder above it, a light above that: the shadow map's lit set
// against exact geometry, integrated along rays just above the floor.
TEST(ReferenceShadowMap, ShadowMapVisibilityApproachesExactGeometry) {
    std::vector<Triangle> triangles = quadAt(2.0);
    const glm::dvec3 a(-6, 0, -6), b(6, 0, -6), c(6, 0, 6), d(-6, 0, 6);
    triangles.push_back({a, b, c});
    triangles.push_back({a, c, d});
    auto bvh = std::make_shared<const vs::reference::TriangleBvh>(triangles);
    vs::scene::Scene scene;
    scene.source = "shadow map test";
    scene.bounds = {{-6, 0, -6}, {6, 2, 6}, false};
    vs::scene::Medium medium;
    medium.sigmaS = glm::dvec3(0.05);
    medium.sigmaA = glm::dvec3(0.02);
    scene.medium = medium;
    for (const vs::scene::LightType type : {vs::scene::LightType::Spot, vs::scene::LightType::Point,
                                            vs::scene::LightType::Directional}) {
        scene.light.type = type;
        scene.light.position = {0.4, 5.0, 0.3};
        scene.light.direction = glm::normalize(glm::dvec3(0.2, -1.0, 0.1));
        scene.light.innerConeAngle = 0.5;
        scene.light.outerConeAngle = 0.9;
        const vs::scene::LightProjection p = vs::scene::makeLightProjection(scene);
        const uint32_t n = type == vs::scene::LightType::Point ? 128 : 256;
        const vs::reference::ShadowMapVisibility map(p, n,
                                                     vs::reference::traceShadowMap(p, n, *bvh));
        const vs::reference::GeometricVisibility exact(scene.light, bvh);
        double sumDiff = 0.0;
        double sum = 0.0;
        int split = 0;
        for (int k = 0; k < 6; ++k) {
            const glm::dvec3 origin(-5.5, 0.3 + 0.2 * k, -1.2 + 0.4 * k);
            const glm::dvec3 dir = glm::normalize(glm::dvec3(1.0, 0.0, 0.05 * k));
            const auto m = vs::reference::integrateRay(scene, origin, dir, 11.0, map, {});
            const auto e = vs::reference::integrateRay(scene, origin, dir, 11.0, exact, {});
            // (The map's staircase edges may split a lit stretch further: no count match.)
            split += e.litIntervals >= 2 ? 1 : 0;
            sumDiff += std::abs(m.scatter.x - e.scatter.x);
            sum += e.scatter.x;
        }
        EXPECT_GE(split, 3) << "the occluder's shadow must cross most rays";
        // A texel is 2 tan(0.9) 3.5 / 256 ~ 0.035 wide at the occluder: ~1% of a 2-unit shadow.
        EXPECT_LT(sumDiff / sum, 0.02) << vs::scene::toString(type);
        RecordProperty(std::string("relativeL1_") + vs::scene::toString(type),
                       std::to_string(sumDiff / sum));
    }
}

}  // namespace
