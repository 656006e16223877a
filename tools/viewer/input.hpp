#pragma once
// The viewer's keys and mouse (README.md lists them):
//   left drag: orbit (fly: look)      right drag: pan      scroll: dolly (fly: speed)
//   W A S D, Q E: fly                 Tab: orbit / fly     R: reset to the scene's camera
//   L + left drag: aim the light      L + scroll: its intensity
//   M: method   P: path   V: AOV   H: overlay   F12: save the frame   Esc: quit

#include <map>

#include "viewer/camera_control.hpp"
#include "viewer/view_state.hpp"

namespace vs::viewer {

class Window;

struct InputActions {
    bool saveFrame = false;
    bool quit = false;
};

class Input {
public:
    /// Applies the mouse and keys since the last frame (`seconds` ago) to `camera` and
    /// `state`; the overlay may have taken the mouse or the keyboard.
    InputActions apply(Window& window, bool mouseTaken, bool keysTaken, double seconds,
                       CameraControl& camera, ViewState& state);

private:
    /// Whether `key` went down since the last frame.
    bool pressed(Window& window, int key);

    std::map<int, bool> down_;
    double lastX_ = 0.0;
    double lastY_ = 0.0;
    bool tracking_ = false;
};

}  // namespace vs::viewer
