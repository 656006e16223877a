#include "viewer/camera_control.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace vs::viewer {

namespace {

// Keeps the view this far (radians) from straight up or down, where yaw is undefined.
constexpr double kPoleMargin = 0.02;

glm::dvec3 rotated(const glm::dvec3& v, double angle, const glm::dvec3& axis) {
    return glm::dvec3(glm::rotate(glm::dmat4(1.0), angle, axis) * glm::dvec4(v, 0.0));
}

}  // namespace

CameraControl::CameraControl(const scene::Camera& home, const scene::Bounds& bounds)
    : home_(home), camera_(home), worldUp_(glm::normalize(home.up)) {
    const scene::Sphere sphere = scene::boundingSphere(bounds);
    const double along = glm::dot(sphere.centre - home.position, home.forward);
    const double distance = std::max(along, 0.5 * sphere.radius);
    homeTarget_ = home.position + distance * home.forward;
    target_ = homeTarget_;
    flySpeed = std::max(sphere.radius, 1e-3);
}

void CameraControl::reset() {
    camera_ = home_;
    target_ = homeTarget_;
}

void CameraControl::place(const scene::Camera& camera) {
    const double distance = glm::length(target_ - camera_.position);
    camera_ = camera;
    target_ = camera.position + distance * camera.forward;
}

void CameraControl::aimAt(const glm::dvec3& forward) {
    camera_.forward = glm::normalize(forward);
    const glm::dvec3 up = worldUp_ - glm::dot(worldUp_, camera_.forward) * camera_.forward;
    camera_.up = glm::normalize(up);
}

void CameraControl::turn(double yaw, double pitch) {
    const glm::dvec3 right = glm::normalize(glm::cross(camera_.forward, camera_.up));
    // Limit the pitch so that the view never reaches the scene's up axis.
    const double elevation = std::asin(std::clamp(glm::dot(camera_.forward, worldUp_), -1.0, 1.0));
    const double limit = M_PI / 2.0 - kPoleMargin;
    const double newElevation = std::clamp(elevation + pitch, -limit, limit);
    const double pitchBy = newElevation - elevation;
    if (mode == CameraMode::Orbit) {
        glm::dvec3 offset = camera_.position - target_;
        offset = rotated(offset, -pitchBy, right);
        offset = rotated(offset, -yaw, worldUp_);
        camera_.position = target_ + offset;
        aimAt(target_ - camera_.position);
        return;
    }
    glm::dvec3 forward = rotated(camera_.forward, pitchBy, right);
    forward = rotated(forward, -yaw, worldUp_);
    aimAt(forward);
    target_ = camera_.position + glm::length(target_ - camera_.position) * camera_.forward;
}

void CameraControl::pan(double right, double up) {
    const double distance = glm::length(target_ - camera_.position);
    const glm::dvec3 r = glm::normalize(glm::cross(camera_.forward, camera_.up));
    const glm::dvec3 shift = distance * (right * r + up * camera_.up);
    camera_.position += shift;
    target_ += shift;
}

void CameraControl::dolly(double steps) {
    if (mode == CameraMode::Fly) {
        flySpeed *= std::pow(1.25, steps);
        return;
    }
    const double distance = glm::length(target_ - camera_.position);
    const double next = std::max(distance * std::pow(0.9, steps), 1e-3);
    camera_.position = target_ - next * camera_.forward;
}

void CameraControl::fly(const glm::dvec3& direction, double seconds) {
    const glm::dvec3 r = glm::normalize(glm::cross(camera_.forward, camera_.up));
    const glm::dvec3 shift =
        flySpeed * seconds *
        (direction.x * r + direction.y * camera_.up + direction.z * camera_.forward);
    camera_.position += shift;
    target_ += shift;
}

}  // namespace vs::viewer
