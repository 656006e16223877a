#include "viewer/input.hpp"

#include <algorithm>
#include <cmath>

#include <GLFW/glfw3.h>
#include <glm/gtc/matrix_transform.hpp>

#include "viewer/window.hpp"

namespace vs::viewer {

namespace {

// Radians the view turns per pixel dragged.
constexpr double kTurnPerPixel = 0.005;

// Seconds of flight one frame moves at most.
constexpr double kLongestFlyStep = 1.0 / 15.0;

bool held(Window& window, int key) {
    return glfwGetKey(window.handle(), key) == GLFW_PRESS;
}

glm::dvec3 rotated(const glm::dvec3& v, double angle, const glm::dvec3& axis) {
    return glm::dvec3(glm::rotate(glm::dmat4(1.0), angle, axis) * glm::dvec4(v, 0.0));
}

void aimLight(scene::Light& light, double yaw, double pitch, const glm::dvec3& worldUp) {
    glm::dvec3 right = glm::cross(light.direction, worldUp);
    if (glm::length(right) < 1e-6) {
        right = glm::cross(light.direction, light.up);
    }
    right = glm::normalize(right);
    glm::dvec3 d = rotated(light.direction, -pitch, right);
    d = rotated(d, -yaw, worldUp);
    light.direction = glm::normalize(d);
    light.up = rotated(rotated(light.up, -pitch, right), -yaw, worldUp);
    light.up = glm::normalize(light.up - glm::dot(light.up, light.direction) * light.direction);
}

}  // namespace

bool Input::pressed(Window& window, int key) {
    const bool now = held(window, key);
    const bool before = down_[key];
    down_[key] = now;
    return now && !before;
}

InputActions Input::apply(Window& window, bool mouseTaken, bool keysTaken, double seconds,
                          CameraControl& camera, ViewState& state) {
    InputActions actions;
    GLFWwindow* w = window.handle();
    double x = 0.0;
    double y = 0.0;
    glfwGetCursorPos(w, &x, &y);
    const double dx = tracking_ ? x - lastX_ : 0.0;
    const double dy = tracking_ ? y - lastY_ : 0.0;
    lastX_ = x;
    lastY_ = y;
    tracking_ = true;
    const double scroll = window.takeScroll();
    const bool lightMode = !keysTaken && held(window, GLFW_KEY_L);

    if (!mouseTaken) {
        const bool left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        const bool right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
        if (lightMode) {
            if (left && state.light.type != scene::LightType::Point) {
                aimLight(state.light, dx * kTurnPerPixel, -dy * kTurnPerPixel, camera.camera().up);
            }
            if (scroll != 0.0) {
                state.light.intensity *= std::pow(1.1, scroll);
            }
        } else {
            if (left) {
                camera.turn(dx * kTurnPerPixel, -dy * kTurnPerPixel);
            }
            if (right) {
                int height = 1;
                glfwGetWindowSize(w, nullptr, &height);
                camera.pan(-dx / double(std::max(height, 1)), dy / double(std::max(height, 1)));
            }
            if (scroll != 0.0) {
                camera.dolly(scroll);
            }
        }
    }
    if (!keysTaken) {
        if (camera.mode == CameraMode::Fly) {
            glm::dvec3 move(0.0);
            move.x = double(held(window, GLFW_KEY_D)) - double(held(window, GLFW_KEY_A));
            move.y = double(held(window, GLFW_KEY_E)) - double(held(window, GLFW_KEY_Q));
            move.z = double(held(window, GLFW_KEY_W)) - double(held(window, GLFW_KEY_S));
            if (move != glm::dvec3(0.0)) {
                // A frame's step, not its whole interval: a frame that waited on shader
                // compiles (lavapipe: up to a second) would otherwise jump the camera a
                // scene radius at once. Below 15 fps flying slows with the frame rate.
                camera.fly(move, std::min(seconds, kLongestFlyStep));
            }
        }
        if (pressed(window, GLFW_KEY_TAB)) {
            camera.mode = camera.mode == CameraMode::Orbit ? CameraMode::Fly : CameraMode::Orbit;
        }
        if (pressed(window, GLFW_KEY_R)) {
            camera.reset();
        }
        if (pressed(window, GLFW_KEY_M)) {
            state.settings.method = state.settings.method == volshadow::Method::Minmax
                                        ? volshadow::Method::Raymarch
                                        : volshadow::Method::Minmax;
        }
        if (pressed(window, GLFW_KEY_P)) {
            state.settings.path = state.settings.path == volshadow::PassForm::Compute
                                      ? volshadow::PassForm::Fragment
                                      : volshadow::PassForm::Compute;
        }
        if (pressed(window, GLFW_KEY_V)) {
            state.aov = static_cast<DisplayAov>((static_cast<int>(state.aov) + 1) % 4);
        }
        if (pressed(window, GLFW_KEY_H)) {
            state.overlay = !state.overlay;
        }
        actions.saveFrame = pressed(window, GLFW_KEY_F12);
        actions.quit = pressed(window, GLFW_KEY_ESCAPE);
    }
    state.camera = camera.camera();
    return actions;
}

}  // namespace vs::viewer
