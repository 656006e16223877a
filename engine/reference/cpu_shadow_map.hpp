#pragma once
// A shadow map traced on the CPU in the layout of scene/light_projection.hpp: each texel's
// central light ray against the triangles. For tests, and for checking the GPU's map.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "reference/triangle_bvh.hpp"
#include "scene/light_projection.hpp"

namespace vs::reference {

/// Where the central light ray of texel (i, j) of `face` starts and which way it goes (unit).
struct TexelRay {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0};
};
TexelRay shadowTexelRay(const scene::LightProjection& projection, uint32_t size, uint32_t face,
                        uint32_t i, uint32_t j);

/// faces * size * size distances (face major, row 0 at v = 0): the distance along each
/// texel's central ray to the first triangle, or scene::kNoOccluder.
std::vector<float> traceShadowMap(const scene::LightProjection& projection, uint32_t size,
                                  const TriangleBvh& bvh);

}  // namespace vs::reference
