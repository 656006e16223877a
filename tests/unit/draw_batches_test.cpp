// scene::batchByMaterial: the camera pass's one draw per material (engine/scene/draw_batches.hpp)
// covers every triangle of the scene's draws exactly once, with the material it was drawn with.

#include <algorithm>
#include <array>
#include <vector>

#include <gtest/gtest.h>

#include "scene/draw_batches.hpp"

namespace vs::scene {
namespace {

using Triangle = std::array<uint32_t, 3>;

// `nodes` draws of one quad each (two triangles), cycling through `materials` materials, with
// every third node's quad drawn as a triangle only and one empty draw, as an IFC export's
// nodes come: many per material, in no order of material.
Scene manyNodes(uint32_t nodes, uint32_t materials) {
    Scene s;
    s.materials.resize(materials);
    for (uint32_t n = 0; n < nodes; ++n) {
        const auto base = static_cast<uint32_t>(s.vertices.size());
        for (int v = 0; v < 4; ++v) {
            s.vertices.push_back(Vertex{glm::vec3(float(n), float(v % 2), float(v / 2)),
                                        glm::vec3(0, 0, 1), glm::vec2(0)});
        }
        DrawRange draw{.firstIndex = static_cast<uint32_t>(s.indices.size()),
                       .indexCount = n % 3 == 0 ? 3u : 6u,
                       .material = (n * 7 + n / 5) % materials};
        s.indices.insert(s.indices.end(), {base, base + 1, base + 2});
        if (draw.indexCount == 6) {
            s.indices.insert(s.indices.end(), {base, base + 2, base + 3});
        }
        s.draws.push_back(draw);
        if (n == nodes / 2) {
            s.draws.push_back(
                DrawRange{.firstIndex = draw.firstIndex, .indexCount = 0, .material = 0});
        }
    }
    return s;
}

// Every triangle with the material it is drawn with, sorted.
std::vector<std::pair<uint32_t, Triangle>> drawnTriangles(const std::vector<uint32_t>& indices,
                                                          const std::vector<DrawRange>& draws) {
    std::vector<std::pair<uint32_t, Triangle>> out;
    for (const DrawRange& d : draws) {
        for (uint32_t i = d.firstIndex; i + 2 < d.firstIndex + d.indexCount; i += 3) {
            out.push_back({d.material, {indices[i], indices[i + 1], indices[i + 2]}});
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

TEST(DrawBatches, OneRangePerMaterialCoversEveryTriangleOnce) {
    const Scene s = manyNodes(216, 20);
    const DrawBatches b = batchByMaterial(s);

    ASSERT_EQ(b.draws.size(), 20u);  // every material is used
    ASSERT_EQ(b.indices.size(), s.indices.size());
    // The ranges tile the batched indices: contiguous, in order, each whole triangles.
    uint32_t next = 0;
    std::vector<bool> seen(s.materials.size(), false);
    for (const DrawRange& d : b.draws) {
        EXPECT_EQ(d.firstIndex, next);
        EXPECT_GT(d.indexCount, 0u);
        EXPECT_EQ(d.indexCount % 3, 0u);
        EXPECT_FALSE(seen.at(d.material)) << "material " << d.material << " has two ranges";
        seen[d.material] = true;
        next += d.indexCount;
    }
    EXPECT_EQ(next, b.indices.size());
    // Each triangle once, with the material the scene drew it with.
    EXPECT_EQ(drawnTriangles(b.indices, b.draws), drawnTriangles(s.indices, s.draws));
}

TEST(DrawBatches, KeepsTheSceneOrderInsideAMaterialAndTheFirstUseOrderOfMaterials) {
    const Scene s = manyNodes(40, 6);
    const DrawBatches b = batchByMaterial(s);
    // The materials in the order of their first draw.
    std::vector<uint32_t> firstUse;
    for (const DrawRange& d : s.draws) {
        if (d.indexCount > 0 &&
            std::find(firstUse.begin(), firstUse.end(), d.material) == firstUse.end()) {
            firstUse.push_back(d.material);
        }
    }
    ASSERT_EQ(b.draws.size(), firstUse.size());
    for (size_t i = 0; i < firstUse.size(); ++i) {
        EXPECT_EQ(b.draws[i].material, firstUse[i]);
        // The range is the concatenation of that material's draws in scene order.
        std::vector<uint32_t> expected;
        for (const DrawRange& d : s.draws) {
            if (d.material == firstUse[i]) {
                expected.insert(expected.end(), s.indices.begin() + d.firstIndex,
                                s.indices.begin() + d.firstIndex + d.indexCount);
            }
        }
        const auto first = b.indices.begin() + b.draws[i].firstIndex;
        EXPECT_EQ(std::vector<uint32_t>(first, first + b.draws[i].indexCount), expected);
    }
}

TEST(DrawBatches, ASceneWithoutGeometryHasNoRanges) {
    const DrawBatches b = batchByMaterial(Scene{});
    EXPECT_TRUE(b.draws.empty());
    EXPECT_TRUE(b.indices.empty());
}

}  // namespace
}  // namespace vs::scene
