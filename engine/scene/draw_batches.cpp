#include "scene/draw_batches.hpp"

namespace vs::scene {

DrawBatches batchByMaterial(const Scene& scene) {
    // Materials in the order they are first drawn, and each one's draws in scene order.
    std::vector<uint32_t> order;
    std::vector<std::vector<const DrawRange*>> byMaterial(scene.materials.size());
    for (const DrawRange& draw : scene.draws) {
        if (draw.indexCount == 0) {
            continue;
        }
        if (byMaterial.at(draw.material).empty()) {
            order.push_back(draw.material);
        }
        byMaterial[draw.material].push_back(&draw);
    }
    DrawBatches batches;
    batches.indices.reserve(scene.indices.size());
    for (uint32_t material : order) {
        DrawRange batch{.firstIndex = static_cast<uint32_t>(batches.indices.size()),
                        .indexCount = 0,
                        .material = material};
        for (const DrawRange* draw : byMaterial[material]) {
            const auto first = scene.indices.begin() + draw->firstIndex;
            batches.indices.insert(batches.indices.end(), first, first + draw->indexCount);
            batch.indexCount += draw->indexCount;
        }
        batches.draws.push_back(batch);
    }
    return batches;
}

}  // namespace vs::scene
