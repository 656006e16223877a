#pragma once
// Settles the camera and the light of a loaded file (scene/gltf_loader.hpp's SceneFile) so
// that any glTF file renders: most assets carry neither a camera nor a KHR_lights_punctual
// light, and some carry several lights.
//
// - No camera: frameBounds(bounds, aspect) (scene/scene_defaults.hpp), with a note.
// - `addLight` (the command line's --light): defaultLight(type, bounds, placement) replaces
//   the file's lights, with a note (that also says when the file's own lights go unused).
// - Otherwise the file's light number `lightIndex` (--light-index, default 0) in traversal
//   order, with a note naming it and the flag when the file has several.
// Refusals (vs::Error, starting with the file or the flag): a file without a light and no
// `addLight` (the message names --light); `lightIndex` out of range (the message names the
// count); `lightIndex` together with `addLight`.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene/gltf_loader.hpp"
#include "scene/scene.hpp"
#include "scene/scene_defaults.hpp"

namespace vs::scene {

struct CompletionOptions {
    double aspect = 4.0 / 3.0;          ///< image width / height: what a framed camera must fit
    std::optional<LightType> addLight;  ///< --light
    LightPlacement placement;  ///< --light-position / -direction / -intensity, for addLight
    std::optional<uint32_t> lightIndex;  ///< --light-index
};

struct CompletedScene {
    Scene scene;  ///< with a camera and a light; the overrides (overrides.hpp) come after
    /// What was decided for the user, one sentence each starting with the file, for stderr.
    std::vector<std::string> notes;
};

CompletedScene completeScene(SceneFile file, const CompletionOptions& options);

/// The file's own camera and first light, or vs::Error "<file>: no camera: ..." / "<file>: no
/// light: ..." (loadScene's rule, for scenes made for volshadow).
Scene requireFileCameraAndLight(SceneFile file);

}  // namespace vs::scene
