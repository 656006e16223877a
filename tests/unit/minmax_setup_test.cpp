// The epipolar setup: settings validation, the coordinates of a ray (alpha and beta rebuild it,
// gamma is the angle at the light), and the rows' alpha arc, the beta range and the column
// range covering every pixel for each position of the epipole.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/error.hpp"
#include "minmax/epipolar_setup.hpp"
#include "minmax/minmax_settings.hpp"
#include "minmax/ray_samples.hpp"
#include "reference/camera_rays.hpp"
#include "support/shipped_scenes.hpp"
#include "support/test_scenes.hpp"

namespace {

using vs::minmax::EpipolarSetup;
using vs::minmax::kPiD;
using vs::minmax::kTwoPi;
using vs::minmax::MinmaxSettings;

// The error names the API field, and no command-line flag: a library caller has none.
void expectField(const MinmaxSettings& s, const std::string& field) {
    try {
        vs::minmax::validateMinmaxSettings(s);
        ADD_FAILURE() << "no error for " << field;
    } catch (const vs::Error& e) {
        EXPECT_EQ(e.field(), field) << e.what();
        EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
    }
}

TEST(MinmaxSettings, ValidationNamesTheField) {
    EXPECT_NO_THROW(vs::minmax::validateMinmaxSettings(MinmaxSettings{}));
    MinmaxSettings s;
    s.slices = 0;
    expectField(s, "minmax.slices");
    s = {};
    s.slices = 4097;
    expectField(s, "minmax.slices");
    s = {};
    s.columns = 4096;  // columns + 1 prefix-sum texels
    expectField(s, "minmax.columns");
    s = {};
    s.directionalColumns = 4096;
    expectField(s, "minmax.directionalColumns");
    s = {};
    s.automaticTermsCap = 0;
    expectField(s, "minmax.automaticTermsCap");
    s = {};
    s.automaticTermsCap = 17;
    expectField(s, "minmax.automaticTermsCap");
    s = {};
    s.terms = 17;
    expectField(s, "minmax.terms");
    s = {};
    s.terms = 0;
    s.errorTarget = 0.0;
    expectField(s, "minmax.errorTarget");
    s = {};
    s.gridBeta = 4;
    expectField(s, "minmax.gridBeta");
    s = {};
    s.epipoleAngle = -0.1;
    expectField(s, "minmax.epipoleAngle");
    s = {};
    s.maxIterations = 0;
    expectField(s, "minmax.maxIterations");
    s = {};
    s.betaTableSize = 1;
    expectField(s, "minmax.betaTableSize");
    s = {};
    s.fallbackSteps = 0;
    expectField(s, "minmax.fallbackSteps");
    s = {};
    s.outerColumnRatio = 0.5;
    expectField(s, "minmax.outerColumnRatio");
    s.outerColumnRatio = 65.0;
    expectField(s, "minmax.outerColumnRatio");
    s = {};
    s.sampleSpacing = 0.5;
    expectField(s, "minmax.sampleSpacing");
    s.sampleSpacing = 65.0;
    expectField(s, "minmax.sampleSpacing");
    s = {};
    s.sampleDepthTolerance = -0.01;
    expectField(s, "minmax.sampleDepthTolerance");
    s.sampleDepthTolerance = 1.0;
    expectField(s, "minmax.sampleDepthTolerance");
    EXPECT_EQ(vs::minmax::svdGridForPhase(0.5), 64u);
    EXPECT_EQ(vs::minmax::svdGridForPhase(-0.7), 128u);
    EXPECT_EQ(vs::minmax::svdGridForPhase(0.9), 256u);
}

// A scene whose camera sits at `eye` looking along `forward` (light at (0, 0, 3)).
vs::scene::Scene cameraScene(vs::scene::LightType type, glm::dvec3 eye, glm::dvec3 forward,
                             glm::dvec3 upHint = {0, 0, 1}) {
    vs::scene::Scene s = vs::test::occluderScene(type);
    s.camera.position = eye;
    s.camera.forward = glm::normalize(forward);
    if (std::abs(glm::dot(s.camera.forward, glm::normalize(upHint))) > 0.99) {
        upHint = {0, 1, 0};
    }
    const glm::dvec3 right = glm::normalize(glm::cross(s.camera.forward, upHint));
    s.camera.up = glm::cross(right, s.camera.forward);
    return s;
}

TEST(MinmaxSetup, CoordinatesRebuildTheRayAndGammaIsTheAngleAtTheLight) {
    const vs::scene::Scene scene =
        cameraScene(vs::scene::LightType::Point, {0.4, -0.2, 0.1}, {0.3, 0.2, 1.0});
    const EpipolarSetup setup = vs::minmax::makeEpipolarSetup(scene, 64, 48, MinmaxSettings{});
    const auto f = setup.frame();
    EXPECT_NEAR(glm::length(setup.l), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(setup.l, setup.u1), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(setup.u1, setup.u2), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(glm::cross(setup.l, setup.u1) - setup.u2), 0.0, 1e-12);
    EXPECT_NEAR(setup.lightDistance, glm::length(scene.light.position - scene.camera.position),
                1e-12);
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    std::uniform_real_distribution<double> len(0.01, 20.0);
    for (int i = 0; i < 2000; ++i) {
        const glm::dvec3 v = glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
        const double s = len(rng);
        const auto p = vs::minmax::pixelCoordinates(f, v, s);
        const glm::dvec3 w = vs::minmax::sliceDirection(setup, p.alpha);
        const glm::dvec3 rebuilt = std::cos(p.beta) * setup.l + std::sin(p.beta) * w;
        EXPECT_NEAR(glm::length(rebuilt - v), 0.0, 1e-12);
        EXPECT_NEAR(p.beta, std::acos(std::clamp(glm::dot(v, setup.l), -1.0, 1.0)), 1e-7);
        // gamma: the angle at the light between the direction back to the eye and the point.
        const glm::dvec3 point = scene.camera.position + s * v;
        const double geometric =
            vs::minmax::angleBetween(glm::normalize(scene.camera.position - scene.light.position),
                                     glm::normalize(point - scene.light.position));
        EXPECT_NEAR(p.end, geometric, 1e-10);
        // Law of sines: s = D sin(gamma) / sin(beta + gamma).
        EXPECT_NEAR(setup.lightDistance * std::sin(p.end) / std::sin(p.beta + p.end), s, 1e-8 * s);
        // The light ray of (alpha, gamma) from the light reaches the point.
        const glm::dvec3 r = vs::minmax::lightRayDirection(setup, p.alpha, p.end);
        EXPECT_NEAR(glm::length(r - glm::normalize(point - scene.light.position)), 0.0, 1e-9);
        // Rows: a pixel's nearest row is within half a row of its alpha.
        const double row = vs::minmax::nearestRow(f, p.row);
        if (setup.fullCircle ||
            std::fmod(p.alpha - setup.alphaStart + 4 * kTwoPi, kTwoPi) <= setup.alphaSpan) {
            const double da = std::remainder(
                p.alpha - vs::minmax::rowAlpha(setup, static_cast<uint32_t>(row)), kTwoPi);
            EXPECT_LE(std::abs(da), 0.5 * setup.alphaSpan / setup.slices * (1 + 1e-9));
        }
    }
}

struct Coverage {
    double alphaLo = 1e9, alphaHi = -1e9;  // pixel alphas relative to alphaStart
    double betaLo = 1e9, betaHi = -1e9;
    double endHi = 0.0;
};

// Every pixel's alpha inside the arc, beta inside [betaMin, betaMax], far-plane end inside
// [0, columnMax].
Coverage checkCoverage(const vs::scene::Scene& scene, uint32_t w, uint32_t h,
                       const MinmaxSettings& settings, const EpipolarSetup& setup) {
    Coverage c;
    const auto f = setup.frame();
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            const glm::dvec3 v = vs::reference::cameraRayDirection(scene.camera, w, h, x, y);
            const double d = vs::reference::farPlaneDistance(scene.camera, v);
            const auto p = vs::minmax::pixelCoordinates(f, v, d);
            const double rel = std::fmod(p.alpha - setup.alphaStart + 4 * kTwoPi, kTwoPi);
            EXPECT_LE(rel, setup.alphaSpan) << x << "," << y;
            c.alphaLo = std::min(c.alphaLo, rel);
            c.alphaHi = std::max(c.alphaHi, rel);
            c.betaLo = std::min(c.betaLo, p.beta);
            c.betaHi = std::max(c.betaHi, p.beta);
            c.endHi = std::max(c.endHi, std::min(p.end, setup.spotGammaLimit));
            // Past a spot light's cone there is no light to hold: columns stop there.
            EXPECT_LE(std::min(p.end, setup.spotGammaLimit), setup.columnMax) << x << "," << y;
        }
    }
    EXPECT_GE(c.betaLo, setup.betaMin - 1e-12);
    EXPECT_LE(c.betaHi, setup.betaMax + 1e-12);
    // Tight: the range is the pixels' range up to the padding / the sub-pixel extrema.
    EXPECT_LT(setup.columnMax, c.endHi * 1.0011);
    if (!setup.fullCircle) {
        const double row = setup.alphaSpan / settings.slices;
        EXPECT_NEAR(c.alphaLo, 0.5 * row, 0.01 * row);
        EXPECT_NEAR(c.alphaHi, setup.alphaSpan - 0.5 * row, 0.01 * row);
    }
    return c;
}

TEST(MinmaxSetup, AlphaArcCoversEveryPixelForEveryEpipolePosition) {
    MinmaxSettings settings;
    settings.slices = 128;
    const uint32_t w = 96, h = 72;
    const glm::dvec3 eye{0.5, -0.3, 0.2};
    const glm::dvec3 toLight = glm::normalize(glm::dvec3(0, 0, 3) - eye);
    const glm::dvec3 across = glm::normalize(glm::cross(toLight, glm::dvec3(1, 0, 0)));
    struct Case {
        const char* name;
        glm::dvec3 forward;
        bool full;
    };
    const Case cases[] = {
        {"on screen", toLight + 0.2 * across, true},
        {"off screen", toLight + 1.5 * across, false},
        {"behind: anti-epipole on screen", -toLight + 0.1 * across, true},
        {"behind, off screen", -toLight + 1.2 * across, false},
        {"at infinity", across, false},
        {"at the screen edge", toLight + 0.4 * across, false},
    };
    for (const vs::scene::LightType type :
         {vs::scene::LightType::Point, vs::scene::LightType::Directional}) {
        for (const Case& c : cases) {
            SCOPED_TRACE(std::string(c.name) +
                         (type == vs::scene::LightType::Point ? " point" : " dir"));
            vs::scene::Scene scene = cameraScene(type, eye, c.forward, toLight);
            if (type == vs::scene::LightType::Directional) {
                scene.light.direction = -toLight;
            }
            const EpipolarSetup setup = vs::minmax::makeEpipolarSetup(scene, w, h, settings);
            if (std::string(c.name) != "at the screen edge") {
                EXPECT_EQ(setup.fullCircle, c.full);
            }
            const Coverage cov = checkCoverage(scene, w, h, settings, setup);
            if (std::string(c.name).rfind("behind", 0) == 0) {
                EXPECT_GT(cov.betaLo, kPiD / 2);  // every visible ray points away
                EXPECT_GT(setup.betaMin, kPiD / 2);
            }
            if (std::string(c.name) == "at infinity") {
                EXPECT_NEAR(cov.betaLo + cov.betaHi, kPiD, 0.2);  // symmetric about pi / 2
            }
        }
    }
}

TEST(MinmaxSetup, EpipoleJustOnAndOffTheScreenEdge) {
    // Walk the light across the top edge of the screen: the arc grows towards 2 pi and becomes
    // the full circle once the epipole is inside the pixel-centre rectangle.
    MinmaxSettings settings;
    settings.slices = 64;
    const uint32_t w = 40, h = 30;
    double lastSpan = 0.0;
    int full = 0;
    for (int i = 0; i <= 10; ++i) {
        vs::scene::Scene scene =
            cameraScene(vs::scene::LightType::Point, {0, 0, 0}, {0, 1, 0}, {0, 0, 1});
        const double tanHalf = std::tan(0.5 * scene.camera.yfov);
        const double ndcY = 1.05 - 0.01 * i;  // top pixel centre at 1 - 1/30
        scene.light.position = glm::dvec3(0.1, 1.0, ndcY * tanHalf) * 5.0;
        const EpipolarSetup setup = vs::minmax::makeEpipolarSetup(scene, w, h, settings);
        checkCoverage(scene, w, h, settings, setup);
        EXPECT_GE(setup.alphaSpan, lastSpan - 1e-12);
        lastSpan = setup.alphaSpan;
        EXPECT_EQ(setup.fullCircle, ndcY <= 1.0 - 1.0 / h) << ndcY;
        full += setup.fullCircle;
    }
    EXPECT_EQ(full, 2);  // ndc 0.96 and 0.95: inside the top pixel centres' row at 1 - 1/30
}

TEST(MinmaxSetup, EyeAtTheLightStaysFinite) {
    vs::scene::Scene scene = vs::test::occluderScene(vs::scene::LightType::Point);
    scene.camera.position = scene.light.position;
    const EpipolarSetup setup = vs::minmax::makeEpipolarSetup(scene, 32, 24, MinmaxSettings{});
    EXPECT_GT(setup.lightDistance, 0.0);
    EXPECT_LT(setup.lightDistance, 1e-4);
    EXPECT_TRUE(std::isfinite(setup.columnMax));
    EXPECT_GT(setup.columnMax, 0.0);
    EXPECT_NEAR(glm::length(setup.l), 1.0, 1e-12);
}

}  // namespace

namespace {

// How far along origin + t dir (t in [0, tMax]) the ray stays in the box: the largest t at
// which it is still inside, or 0 when it never enters. A slab test; a zero component of dir
// is an infinite slope, not a NaN. What the knee tests ask of a light ray.
double distanceInside(const vs::scene::Bounds& bounds, const glm::dvec3& origin,
                      const glm::dvec3& dir, double tMax) {
    if (bounds.empty) {
        return 0.0;
    }
    double enter = 0.0, leave = tMax;
    for (int a = 0; a < 3; ++a) {
        if (dir[a] == 0.0) {
            if (origin[a] < bounds.min[a] || origin[a] > bounds.max[a]) {
                return 0.0;  // parallel to this slab and outside it
            }
            continue;
        }
        const double t1 = (bounds.min[a] - origin[a]) / dir[a];
        const double t2 = (bounds.max[a] - origin[a]) / dir[a];
        enter = std::max(enter, std::min(t1, t2));
        leave = std::min(leave, std::max(t1, t2));
    }
    return enter <= leave ? leave : 0.0;
}

}  // namespace

// window_room: the light outside sees the closed room within 0.84 rad of the eye, but the
// rays through its window run on into the fog around the light, 3.1 rad of gamma in all. No
// light ray past the knee meets the room, so those columns are lit end to end and are made
// outerColumnRatio times wider; the room's light rays get most columns. The mapping is
// continuous, invertible, and ends where the range does.
TEST(MinmaxSetup, ColumnsPastTheScenesBoundsAreWider) {
    const vs::scene::Scene scene = vs::test::shipped("window_room.gltf");
    const uint32_t w = 128, h = 96;
    MinmaxSettings settings;
    settings.columns = 1024;
    const EpipolarSetup equal = [&] {
        MinmaxSettings s = settings;
        s.outerColumnRatio = 1.0;
        return vs::minmax::makeEpipolarSetup(scene, w, h, s);
    }();
    EXPECT_EQ(equal.columnMap.kneeColumn, 1024.0);
    EXPECT_DOUBLE_EQ(equal.columnMap.width, equal.columnMax / 1024.0);
    EXPECT_DOUBLE_EQ(equal.columnMap.outerWidth, equal.columnMap.width);

    const EpipolarSetup setup = vs::minmax::makeEpipolarSetup(scene, w, h, settings);
    EXPECT_DOUBLE_EQ(setup.columnMax, equal.columnMax);    // the same range, split
    EXPECT_LT(setup.boundsEndMax, 0.3 * setup.columnMax);  // measured 0.84 of 3.14 rad
    // Past the knee no light ray of any slice meets the bounds; just before it one does.
    bool metBeforeTheKnee = false;
    for (int k = 0; k < 720; ++k) {
        const double alpha = kTwoPi * k / 720.0;
        for (double gamma :
             {setup.boundsEndMax, 0.5 * (setup.boundsEndMax + setup.columnMax), setup.columnMax}) {
            const glm::dvec3 dir = vs::minmax::lightRayDirection(setup, alpha, gamma);
            EXPECT_EQ(distanceInside(scene.bounds, setup.lightPosition, dir, 1e3), 0.0)
                << alpha << " " << gamma;
        }
        const glm::dvec3 before =
            vs::minmax::lightRayDirection(setup, alpha, 0.99 * setup.boundsEndMax);
        metBeforeTheKnee |= distanceInside(scene.bounds, setup.lightPosition, before, 1e3) > 0.0;
    }
    EXPECT_TRUE(metBeforeTheKnee) << "the knee is not tight";

    const vs::minmax::ColumnMapping<double>& m = setup.columnMap;
    EXPECT_EQ(m.kneeColumn, std::round(m.kneeColumn));  // on a column edge
    EXPECT_DOUBLE_EQ(m.kneeEnd, setup.boundsEndMax);
    EXPECT_DOUBLE_EQ(m.end(m.kneeColumn), m.kneeEnd);
    EXPECT_NEAR(m.end(1024.0), setup.columnMax, 1e-12 * setup.columnMax);
    // The knee rounded to an edge moves the ratio by at most a column's share.
    EXPECT_NEAR(m.outerWidth / m.width, settings.outerColumnRatio,
                settings.outerColumnRatio * 2.0 / (1024.0 - m.kneeColumn));
    // Inside the room the columns are 2.8x as fine as equal ones (3.1 / (0.84 + 2.3 / 8)).
    EXPECT_GT(equal.columnMap.width / m.width, 2.5);
    for (double x : {0.0, 0.25, 1.0, 17.5, m.kneeColumn - 0.5, m.kneeColumn, m.kneeColumn + 0.5,
                     900.25, 1024.0}) {
        EXPECT_NEAR(m.coordinate(m.end(x)), x, 1e-9) << x;
    }
    EXPECT_NEAR(m.end(m.kneeColumn - 1e-9), m.kneeEnd, 1e-8);  // continuous at the knee
}

// No knee where light rays meeting the bounds span the whole range: a spot light whose columns
// already stop at its cone (colonnade), a directional light over bounds that reach 44 m from
// the eye's light line, beyond its 35 m range (canopy), and a scene without geometry.
TEST(MinmaxSetup, NoKneeWhereTheBoundsHoldTheWholeRange) {
    for (const char* name : {"colonnade.gltf", "unshadowed.gltf", "canopy.gltf"}) {
        SCOPED_TRACE(name);
        const vs::scene::Scene scene = vs::test::shipped(name);
        const EpipolarSetup setup = vs::minmax::makeEpipolarSetup(scene, 128, 96, MinmaxSettings{});
        EXPECT_DOUBLE_EQ(setup.boundsEndMax, setup.columnMax);
        EXPECT_EQ(setup.columnMap.kneeColumn, double(setup.columns));
        EXPECT_DOUBLE_EQ(setup.columnMap.width, setup.columnMax / setup.columns);
    }
}

// minmax.directionalColumns sets a directional light's columns and no other light's; 0 leaves
// every light on minmax.columns.
TEST(MinmaxSetup, DirectionalColumnsAreADirectionalLightsOnly) {
    MinmaxSettings m;
    m.columns = 300;
    m.directionalColumns = 1200;
    for (const auto type : {vs::scene::LightType::Point, vs::scene::LightType::Spot,
                            vs::scene::LightType::Directional}) {
        SCOPED_TRACE(vs::scene::toString(type));
        const vs::scene::Scene scene = vs::test::occluderScene(type);
        const bool directional = type == vs::scene::LightType::Directional;
        EXPECT_EQ(vs::minmax::makeEpipolarSetup(scene, 64, 48, m).columns,
                  directional ? 1200u : 300u);
        MinmaxSettings same = m;
        same.directionalColumns = 0;
        EXPECT_EQ(vs::minmax::makeEpipolarSetup(scene, 64, 48, same).columns, 300u);
    }
}

// distanceInside (above): where a ray leaves the box, from inside, from outside, missing it,
// parallel to a slab, and cut by tMax.
TEST(SceneBounds, DistanceInsideIsWhereTheRayLeavesTheBox) {
    const vs::scene::Bounds box{.min = {-1, -1, -1}, .max = {1, 2, 3}, .empty = false};
    EXPECT_DOUBLE_EQ(distanceInside(box, {0, 0, 0}, {0, 0, 1}, 100.0), 3.0);
    EXPECT_DOUBLE_EQ(distanceInside(box, {0, 0, -5}, {0, 0, 1}, 100.0), 8.0);
    EXPECT_DOUBLE_EQ(distanceInside(box, {0, 0, -5}, {0, 0, 1}, 6.0), 6.0);
    EXPECT_DOUBLE_EQ(distanceInside(box, {0, 0, -5}, {0, 0, -1}, 100.0), 0.0);
    EXPECT_DOUBLE_EQ(distanceInside(box, {5, 0, 0}, {0, 0, 1}, 100.0), 0.0);
    EXPECT_DOUBLE_EQ(distanceInside(box, {0, 0, 0}, {0, 0, 1}, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(distanceInside({}, {0, 0, 0}, {0, 0, 1}, 100.0), 0.0);
}

// Epipolar sampling's grid (minmax/ray_samples.hpp): a row spans the pixel rays' beta range in
// steps of `spacing` pixels at the image centre's pixel angle, 2 tan(yfov / 2) / height: ceil(
// range / (spacing x that angle)) + 1 samples, the last at betaMax; spacing 0 samples nothing.
TEST(RaySamples, ARowCoversTheBetaRangeAtTheSpacing) {
    const vs::scene::Scene scene = vs::test::occluderScene(vs::scene::LightType::Point);
    const vs::minmax::EpipolarSetup setup =
        vs::minmax::makeEpipolarSetup(scene, 200, 100, vs::minmax::MinmaxSettings{});
    const double range = setup.betaMax - setup.betaMin;
    ASSERT_GT(range, 0.1);
    const double pixelAngle = 2.0 * std::tan(0.5 * scene.camera.yfov) / 100.0;
    for (const double spacing : {1.0, 4.0, 8.0}) {
        SCOPED_TRACE(spacing);
        const vs::minmax::RaySampleGrid grid =
            vs::minmax::raySampleGrid(setup, scene.camera.yfov, spacing);
        EXPECT_EQ(grid.columns, uint32_t(std::ceil(range / (pixelAngle * spacing))) + 1);
        EXPECT_DOUBLE_EQ(grid.betaStart, setup.betaMin);
        EXPECT_NEAR(grid.betaStart + (grid.columns - 1) * grid.betaStep, setup.betaMax, 1e-12);
        EXPECT_DOUBLE_EQ(grid.margin, 3.0 * spacing + 2.0);
    }
    EXPECT_EQ(vs::minmax::raySampleGrid(setup, scene.camera.yfov, 0.0).columns, 0u);
}
