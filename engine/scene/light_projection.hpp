#pragma once
// How the light's shadow map is laid out, in one place for the GPU passes (which render and
// sample it) and the CPU reference (which reads the same map back).
//
// Every shadow map texel stores, in R32F, the distance along its central light ray from the
// light to the first surface (directional: from the map's start plane along the light
// direction); texels that see no surface store kNoOccluder.
//   spot:        one square map, perspective through the outer cone. A unit direction w from
//                the light with local coordinates x = w.right, y = w.up, z = w.forward (z>0)
//                lands at u = 0.5 + 0.5 (x/z)/tanHalf, v = 0.5 - 0.5 (y/z)/tanHalf.
//   point:       a cube map (Vulkan face order +X,-X,+Y,-Y,+Z,-Z and face orientation),
//                90 degrees per face.
//   directional: one orthographic map over the scene's bounding sphere seen along the light:
//                u = 0.5 + 0.5 (p - centre).right / radius, v = 0.5 - 0.5 (p - centre).up / radius,
//                stored value t = (p - start).forward where start = centre - radius forward.
// Texel (i, j) covers u in [i/N, (i+1)/N), v in [j/N, (j+1)/N); lookups take the nearest
// texel (point sampling at texel centres).

#include <array>
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vs::scene {

inline constexpr float kNoOccluder = 1.0e30f;
/// Largest spot cone half-angle the perspective map accepts (a wider cone is refused).
inline constexpr double kMaxSpotMapHalfAngle = 1.4835298641951802;  // 85 degrees

struct LightProjection {
    LightType type = LightType::Point;
    glm::dvec3 origin{0.0};     ///< light position, or the directional map's start-plane centre
    glm::dvec3 right{1, 0, 0};  ///< light frame, unit, right-handed: right x up = -forward
    glm::dvec3 up{0, 1, 0};
    glm::dvec3 forward{0, 0, -1};  ///< the direction light travels
    double tanHalf = 1.0;          ///< spot: tan of the map's half angle
    double radius = 1.0;           ///< directional: half extent of the map
    double depthRange = 1.0;       ///< far limit for rasterising: largest distance of interest
    double nearPlane = 0.01;       ///< near limit for rasterising point/spot maps
    uint32_t faces = 1;            ///< 6 for a cube map

    /// View-projection matrices (Vulkan clip space, depth 0..1) for each face.
    std::array<glm::mat4, 6> viewProjection{};
};

/// Vulkan's cube-face selection (spec, "Cube Map Face Selection"): for face f, the major
/// axis m, and the s and t axes whose ratios to |m| give the face coordinates.
struct CubeFaceAxes {
    glm::dvec3 s, t, m;
};
inline constexpr std::array<CubeFaceAxes, 6> kCubeFaces{{
    {{0, 0, -1}, {0, -1, 0}, {1, 0, 0}},
    {{0, 0, 1}, {0, -1, 0}, {-1, 0, 0}},
    {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
    {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},
    {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}},
    {{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}},
}};

/// The shadow-map layout for the scene's light. `bounds` limit the depth range.
LightProjection makeLightProjection(const Scene& scene);

/// Where a world point falls in the map: face, texel coordinates (continuous, in texels) and
/// the distance that the map stores for comparison. `valid` is false outside a spot cone map.
struct ShadowLookup {
    bool valid = false;
    uint32_t face = 0;
    glm::dvec2 texel{0.0};  ///< (u, v) * N
    double distance = 0.0;
};

ShadowLookup projectToShadowMap(const LightProjection& projection, uint32_t size,
                                const glm::dvec3& point);

/// Visibility of a world point from a read-back shadow map (faces * size * size floats, face
/// major, row 0 at v = 0). Uses the same bias as the GPU shaders (shaders/common/shadow.glsl).
bool litByShadowMap(const LightProjection& projection, uint32_t size, std::span<const float> texels,
                    const glm::dvec3& point);

/// Relative and absolute comparison slack, shared with shaders/common/shadow.glsl.
inline constexpr double kShadowRelativeBias = 2.0e-3;
inline constexpr double kShadowAbsoluteBias = 1.0e-4;  ///< times the light projection's depthRange

}  // namespace vs::scene
