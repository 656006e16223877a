#pragma once
// The shipped scenes (scenes/*.gltf) as the tests load them.

#include <string>

#include "scene/scene.hpp"

namespace vs::test {

/// scenes/<fileName>, e.g. shipped("colonnade.gltf").
scene::Scene shipped(const std::string& fileName);

}  // namespace vs::test
