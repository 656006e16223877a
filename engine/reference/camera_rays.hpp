#pragma once
// Camera rays of the reference: one ray per pixel through its centre, from the eye (not from
// the near plane), ending at the far plane unless a surface comes first.

#include <cstdint>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vs::reference {

/// Unit direction of the ray through the centre of pixel (x, y) of a width x height image,
/// y = 0 the top row: normalize(forward + ndc.x tan(yfov/2) aspect right + ndc.y tan(yfov/2) up)
/// with ndc = ((x + 0.5) / W * 2 - 1, 1 - (y + 0.5) / H * 2), aspect = W / H and
/// right = cross(forward, up).
glm::dvec3 cameraRayDirection(const scene::Camera& camera, uint32_t width, uint32_t height,
                              uint32_t x, uint32_t y);

/// Distance along the unit `direction` from the eye to the far plane: zfar / dot(direction,
/// forward). Throws for a direction that does not point into the view (dot <= 0).
double farPlaneDistance(const scene::Camera& camera, const glm::dvec3& direction);

/// Distance along `direction` to the near plane, where rasterised surfaces start.
double nearPlaneDistance(const scene::Camera& camera, const glm::dvec3& direction);

}  // namespace vs::reference
