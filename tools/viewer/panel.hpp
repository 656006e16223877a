#pragma once
// The overlay's panel: frame times (CPU ms per frame, GPU ms per pass, frame rate), what the
// last frame redid, the SVD terms and residual, and every control of the view: camera,
// light, medium, method, path, AOV and each min-max and ray-march setting.

#include <string>

#include "viewer/camera_control.hpp"
#include "viewer/frame_log.hpp"
#include "viewer/view_state.hpp"

namespace vs::viewer {

struct PanelActions {
    bool saveFrame = false;
    bool quit = false;
};

/// Draws the panel (between Overlay::begin and end); edits `state` and `camera`.
/// `startMedium` is what turning the medium back on restores; `error` the last refusal of a
/// setting (shown until the next change), `lastSaved` the last files written.
PanelActions drawPanel(ViewState& state, CameraControl& camera, const scene::Medium& startMedium,
                       const FrameLog& log, const std::string& device, const std::string& error,
                       const std::string& lastSaved);

}  // namespace vs::viewer
