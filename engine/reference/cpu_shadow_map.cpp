#include "reference/cpu_shadow_map.hpp"

#include <array>
#include <limits>

#include "core/error.hpp"

namespace vs::reference {

using scene::kCubeFaces;

TexelRay shadowTexelRay(const scene::LightProjection& p, uint32_t size, uint32_t face, uint32_t i,
                        uint32_t j) {
    if (size == 0 || i >= size || j >= size || face >= p.faces) {
        fail("shadowTexelRay: texel ({}, {}) of face {} outside a {}-face {}x{} map", i, j, face,
             p.faces, size, size);
    }
    const double n = static_cast<double>(size);
    const double a = 2.0 * (static_cast<double>(i) + 0.5) / n - 1.0;  // 2u - 1
    const double b = 2.0 * (static_cast<double>(j) + 0.5) / n - 1.0;  // 2v - 1
    switch (p.type) {
        case scene::LightType::Directional:
            return {p.origin + a * p.radius * p.right - b * p.radius * p.up, p.forward};
        case scene::LightType::Spot:
            return {p.origin,
                    glm::normalize(p.forward + a * p.tanHalf * p.right - b * p.tanHalf * p.up)};
        case scene::LightType::Point:
            break;
    }
    const scene::CubeFaceAxes& f = kCubeFaces[face];
    return {p.origin, glm::normalize(f.m + a * f.s + b * f.t)};
}

std::vector<float> traceShadowMap(const scene::LightProjection& p, uint32_t size,
                                  const TriangleBvh& bvh) {
    std::vector<float> texels(static_cast<size_t>(p.faces) * size * size, scene::kNoOccluder);
    for (uint32_t face = 0; face < p.faces; ++face) {
        for (uint32_t j = 0; j < size; ++j) {
            for (uint32_t i = 0; i < size; ++i) {
                const TexelRay ray = shadowTexelRay(p, size, face, i, j);
                const std::optional<double> hit = bvh.closestHit(
                    ray.origin, ray.direction, 0.0, std::numeric_limits<double>::infinity());
                if (hit) {
                    texels[(static_cast<size_t>(face) * size + j) * size + i] =
                        static_cast<float>(*hit);
                }
            }
        }
    }
    return texels;
}

}  // namespace vs::reference
