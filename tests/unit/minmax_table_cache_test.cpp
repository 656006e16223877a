// The SVD tables' cache (passes/minmax/table_cache.hpp): a hit gives the very tables a fresh
// computation would, every input the tables read changes the key (and the tables), the
// settings they do not read leave it alone, and the least recently used entry goes first.

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "minmax/epipolar_setup.hpp"
#include "minmax/scattering_tables.hpp"
#include "passes/minmax/table_cache.hpp"
#include "support/test_scenes.hpp"

namespace {

using vs::minmax::MinmaxSettings;
using vs::passes::TableCache;
using vs::passes::TableKey;

constexpr uint32_t kWidth = 64;
constexpr uint32_t kHeight = 48;

vs::scene::Scene pointScene() {
    vs::scene::Scene s = vs::test::occluderScene(vs::scene::LightType::Point);
    s.medium = vs::scene::Medium{glm::dvec3(0.2, 0.1, 0.05), glm::dvec3(0.05), 0.3};
    return s;
}

MinmaxSettings smallSettings() {
    MinmaxSettings m;
    m.slices = 64;
    m.columns = 64;
    return m;
}

TableKey keyOf(const vs::scene::Scene& s, const MinmaxSettings& m) {
    const vs::minmax::EpipolarSetup setup = vs::minmax::makeEpipolarSetup(s, kWidth, kHeight, m);
    return {vs::minmax::tableInputs(s, setup, m), false};
}

vs::minmax::ScatteringTables freshTables(const vs::scene::Scene& s, const MinmaxSettings& m) {
    const vs::minmax::EpipolarSetup setup = vs::minmax::makeEpipolarSetup(s, kWidth, kHeight, m);
    return vs::minmax::makeScatteringTables(s, setup, m);
}

TEST(MinmaxTableCache, AHitGivesTheTablesAFreshComputationWould) {
    const vs::scene::Scene s = pointScene();
    TableCache cache;
    const TableCache::Lookup first = cache.get(keyOf(s, smallSettings()));
    const TableCache::Lookup second = cache.get(keyOf(s, smallSettings()));
    EXPECT_TRUE(first.computed);
    EXPECT_FALSE(second.computed);
    EXPECT_EQ(first.set.get(), second.set.get());
    EXPECT_EQ(cache.computations(), 1u);
    const vs::minmax::ScatteringTables fresh = freshTables(s, smallSettings());
    EXPECT_EQ(second.set->tables.terms, fresh.terms);
    EXPECT_EQ(second.set->tables.b, fresh.b);
    EXPECT_EQ(second.set->tables.p, fresh.p);
    EXPECT_EQ(second.set->tables.gammaColumn, fresh.gammaColumn);
}

struct Change {
    std::string what;
    std::function<void(vs::scene::Scene&, MinmaxSettings&)> apply;
};

// Each input the tables depend on: changing it changes the key and the tables themselves, so
// a cache keyed on less would hand out stale tables.
TEST(MinmaxTableCache, EveryInputTheTablesReadChangesTheKeyAndTheTables) {
    const std::vector<Change> changes = {
        {"camera position (light distance, beta range)",
         [](vs::scene::Scene& s, MinmaxSettings&) { s.camera.position.x += 0.1; }},
        {"camera direction (beta range)",
         [](vs::scene::Scene& s, MinmaxSettings&) {
             vs::test::aimCamera(s.camera, s.camera.forward + glm::dvec3(0.05, 0.0, 0.0));
         }},
        {"camera far plane (farthest ray)",
         [](vs::scene::Scene& s, MinmaxSettings&) { s.camera.zfar *= 0.5; }},
        {"sigma_s", [](vs::scene::Scene& s, MinmaxSettings&) { s.medium->sigmaS.y += 0.01; }},
        {"sigma_a", [](vs::scene::Scene& s, MinmaxSettings&) { s.medium->sigmaA.z += 0.01; }},
        {"g", [](vs::scene::Scene& s, MinmaxSettings&) { s.medium->g = 0.5; }},
        {"light intensity", [](vs::scene::Scene& s, MinmaxSettings&) { s.light.intensity *= 2.0; }},
        {"light position", [](vs::scene::Scene& s, MinmaxSettings&) { s.light.position.y += 0.1; }},
        {"columns", [](vs::scene::Scene&, MinmaxSettings& m) { m.columns = 96; }},
        {"terms", [](vs::scene::Scene&, MinmaxSettings& m) { m.terms = 6; }},
        {"SVD grid", [](vs::scene::Scene&, MinmaxSettings& m) { m.gridBeta = m.gridGamma = 48; }},
        {"B table size", [](vs::scene::Scene&, MinmaxSettings& m) { m.betaTableSize = 128; }},
        {"error target (terms 0)",
         [](vs::scene::Scene&, MinmaxSettings& m) {
             m.terms = 0;
             m.errorTarget = 1e-2;
         }},
    };
    const vs::scene::Scene base = pointScene();
    const TableKey baseKey = keyOf(base, smallSettings());
    const vs::minmax::ScatteringTables baseTables = freshTables(base, smallSettings());
    for (const Change& c : changes) {
        SCOPED_TRACE(c.what);
        vs::scene::Scene s = base;
        MinmaxSettings m = smallSettings();
        c.apply(s, m);
        if (c.what.rfind("error target", 0) == 0) {
            // terms 0 against terms 4 is a change of its own; compare two error targets.
            MinmaxSettings other = m;
            other.errorTarget = 1e-4;
            EXPECT_FALSE(keyOf(s, m) == keyOf(s, other));
            EXPECT_NE(freshTables(s, m).terms, freshTables(s, other).terms);
            continue;
        }
        EXPECT_FALSE(keyOf(s, m) == baseKey);
        const vs::minmax::ScatteringTables changed = freshTables(s, m);
        EXPECT_TRUE(changed.b != baseTables.b || changed.p != baseTables.p);
    }
    // The epipole angle trims the beta range only when the epipole is near the view: with
    // the camera facing the light it changes the key and the tables; looking away (the base
    // scene, beta above 0.05 everywhere) it changes neither.
    vs::scene::Scene facing = base;
    vs::test::aimCamera(facing.camera, facing.light.position - facing.camera.position);
    MinmaxSettings wider = smallSettings();
    wider.epipoleAngle = 0.05;
    EXPECT_FALSE(keyOf(facing, wider) == keyOf(facing, smallSettings()));
    EXPECT_NE(freshTables(facing, wider).b, freshTables(facing, smallSettings()).b);
    EXPECT_TRUE(keyOf(base, wider) == baseKey);
}

// What the tables do not read leaves the key alone: a frame that changes only these takes its
// tables from the cache.
TEST(MinmaxTableCache, SettingsTheTablesDoNotReadHitTheCache) {
    const vs::scene::Scene s = pointScene();
    TableCache cache;
    (void)cache.get(keyOf(s, smallSettings()));
    const std::vector<std::function<void(MinmaxSettings&)>> unread = {
        [](MinmaxSettings& m) { m.slices = 128; },
        [](MinmaxSettings& m) { m.maxIterations = 64; },
        [](MinmaxSettings& m) { m.fallbackSteps = 16; },
        [](MinmaxSettings& m) { m.minRaySpan = 0.125; },
        [](MinmaxSettings& m) { m.tailCells = 2.0; },
    };
    for (size_t i = 0; i < unread.size(); ++i) {
        MinmaxSettings m = smallSettings();
        unread[i](m);
        EXPECT_FALSE(cache.get(keyOf(s, m)).computed) << "setting " << i;
    }
    EXPECT_EQ(cache.computations(), 1u);
}

TEST(MinmaxTableCache, TheLeastRecentlyUsedEntryGoesFirst) {
    const vs::scene::Scene s = pointScene();
    const auto withTerms = [&](uint32_t terms) {
        MinmaxSettings m = smallSettings();
        m.terms = terms;
        return keyOf(s, m);
    };
    TableCache cache(2);
    EXPECT_TRUE(cache.get(withTerms(1)).computed);
    EXPECT_TRUE(cache.get(withTerms(2)).computed);
    EXPECT_FALSE(cache.get(withTerms(1)).computed);  // 1 is now the most recent
    EXPECT_TRUE(cache.get(withTerms(3)).computed);   // evicts 2
    EXPECT_FALSE(cache.get(withTerms(1)).computed);
    EXPECT_TRUE(cache.get(withTerms(2)).computed);
    EXPECT_EQ(cache.computations(), 4u);
}

}  // namespace
