#pragma once
// A host's camera and depth input in volshadow's terms: the scene::Camera whose pixel rays the
// passes trace, and the constants that turn the host's depth into surface distances.

#include "passes/host_io/host_params.hpp"
#include "scene/scene.hpp"
#include "volshadow/inputs.hpp"

namespace vs::api {

struct HostView {
    scene::Camera camera;
    passes::HostDepthParams depth{};
    /// The host's rows run bottom to top (a GL-style projection, [1][1] > 0).
    bool flipRows = false;
};

/// Throws vs::Error naming the field ("camera.projection", "depth.format") of a camera or
/// depth input volshadow cannot use, and why.
HostView hostView(const volshadow::CameraInput& camera, const volshadow::DepthInput& depth);

}  // namespace vs::api
