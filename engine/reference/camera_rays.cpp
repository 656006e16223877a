#include "reference/camera_rays.hpp"

#include <cmath>

#include "core/error.hpp"

namespace vs::reference {

glm::dvec3 cameraRayDirection(const scene::Camera& camera, uint32_t width, uint32_t height,
                              uint32_t x, uint32_t y) {
    if (width == 0 || height == 0 || x >= width || y >= height) {
        fail("cameraRayDirection: pixel ({}, {}) outside a {}x{} image", x, y, width, height);
    }
    const double ndcX = (static_cast<double>(x) + 0.5) / static_cast<double>(width) * 2.0 - 1.0;
    const double ndcY = 1.0 - (static_cast<double>(y) + 0.5) / static_cast<double>(height) * 2.0;
    const double tanHalf = std::tan(0.5 * camera.yfov);
    const double aspect = static_cast<double>(width) / static_cast<double>(height);
    const glm::dvec3 right = glm::cross(camera.forward, camera.up);
    return glm::normalize(camera.forward + ndcX * tanHalf * aspect * right +
                          ndcY * tanHalf * camera.up);
}

namespace {

double alongForward(const scene::Camera& camera, const glm::dvec3& direction) {
    const double c = glm::dot(direction, camera.forward);
    if (!(c > 0.0)) {
        fail(
            "camera ray direction ({}, {}, {}) does not point into the view (dot with "
            "forward = {})",
            direction.x, direction.y, direction.z, c);
    }
    return c;
}

}  // namespace

double farPlaneDistance(const scene::Camera& camera, const glm::dvec3& direction) {
    return camera.zfar / alongForward(camera, direction);
}

double nearPlaneDistance(const scene::Camera& camera, const glm::dvec3& direction) {
    return camera.znear / alongForward(camera, direction);
}

}  // namespace vs::reference
