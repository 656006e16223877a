#pragma once
// The viewer's camera: orbit about a target (drag to turn, scroll to dolly, right-drag to pan)
// or fly (WASD, Q/E down and up, drag to look), and reset to the scene's own camera.

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vs::viewer {

enum class CameraMode { Orbit, Fly };

class CameraControl {
public:
    /// `home` is the scene's camera; the orbit target starts where its view axis passes the
    /// centre of `bounds`.
    CameraControl(const scene::Camera& home, const scene::Bounds& bounds);

    void reset();
    /// Orbit: turns the camera about the target by `yaw` (about the scene's up) and `pitch`
    /// (radians). Fly: turns the view direction in place.
    void turn(double yaw, double pitch);
    /// Moves camera and target across the view by fractions of the target distance.
    void pan(double right, double up);
    /// Orbit: moves toward the target by `steps` (each a tenth of the distance). Fly: changes
    /// the speed.
    void dolly(double steps);
    /// Fly: moves by `seconds` at the fly speed along the camera's right, up and forward.
    void fly(const glm::dvec3& direction, double seconds);
    /// Places the camera (a script's key frame, a settings edit), keeping the mode.
    void place(const scene::Camera& camera);

    const scene::Camera& camera() const { return camera_; }
    CameraMode mode = CameraMode::Orbit;
    double flySpeed = 1.0;  ///< scene units per second

private:
    void aimAt(const glm::dvec3& forward);

    scene::Camera home_;
    scene::Camera camera_;
    glm::dvec3 homeTarget_;
    glm::dvec3 target_;
    glm::dvec3 worldUp_;
};

}  // namespace vs::viewer
