#pragma once
// Where each camera ray of the reference ends: the first surface, from a camera distance map
// read back from the GPU or from exact ray/triangle hits. Rays that meet none end at the far
// plane (renderReference decides that).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include <glm/glm.hpp>

#include "image/float_image.hpp"
#include "reference/triangle_bvh.hpp"
#include "scene/scene.hpp"

namespace vs::reference {

/// Distance from the eye along the unit `direction` of pixel (x, y) to the first surface, or
/// nothing. Called from several threads at once.
using SurfaceDistance = std::function<std::optional<double>(
    uint32_t x, uint32_t y, const glm::dvec3& origin, const glm::dvec3& direction)>;

/// No surfaces: every ray runs to the far plane.
SurfaceDistance noSurfaces();

/// What a read-back camera map stores per pixel.
enum class DistanceMapKind {
    AlongRay,   ///< distance from the eye along the pixel's ray
    ViewDepth,  ///< linear depth along the camera's forward axis
};

/// A one-channel map of the image's size. Non-finite, negative, and values at or above
/// half of scene::kNoOccluder mean "no surface".
SurfaceDistance surfacesFromDistanceMap(FloatImage map, const scene::Camera& camera,
                                        DistanceMapKind kind = DistanceMapKind::AlongRay);

/// Exact first hits against the triangles, beyond the near plane (which clips rasterised
/// geometry on the GPU too).
SurfaceDistance surfacesFromGeometry(std::shared_ptr<const TriangleBvh> bvh,
                                     const scene::Camera& camera);

}  // namespace vs::reference
