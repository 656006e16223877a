#pragma once
// The scenes volshadow ships (scenes/README.md says what each one is for).

#include <vector>

#include "scene_desc.hpp"

namespace vs::scenegen {

SceneDesc makeColonnade();
SceneDesc makeWindowRoom();
SceneDesc makeProjector();
SceneDesc makeCanopy();
SceneDesc makeUnshadowed();

/// All of them, in a fixed order.
std::vector<SceneDesc> makeAllScenes();

}  // namespace vs::scenegen
