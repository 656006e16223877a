#pragma once
// The scene `volshadow render` uses when given none: scenes/colonnade.gltf, compiled into the
// binary at build time so the binary runs from anywhere.

#include <cstddef>
#include <span>

namespace vs::cli {

std::span<const std::byte> defaultSceneBytes();
inline constexpr const char* kDefaultSceneName = "scenes/colonnade.gltf (built in)";

}  // namespace vs::cli
