#pragma once
// The scene's draws regrouped by material, for the geometry passes: a glTF file from an IFC or
// CAD export has a mesh per node (hundreds of DrawRanges) but a few dozen materials, and the
// camera pass changes its descriptors and push constants per draw.

#include <cstdint>
#include <vector>

#include "scene/scene.hpp"

namespace vs::scene {

struct DrawBatches {
    /// Scene::indices reordered so that each material's triangles are contiguous.
    std::vector<uint32_t> indices;
    /// One range of `indices` per material that has triangles, in the order of each
    /// material's first draw in Scene::draws; inside a range the draws keep the scene's order.
    std::vector<DrawRange> draws;
};

/// Groups `scene.draws` by material. Every index of the scene's draws appears in exactly one
/// range, and the triangles of a range are exactly those the scene draws with its material.
DrawBatches batchByMaterial(const Scene& scene);

}  // namespace vs::scene
