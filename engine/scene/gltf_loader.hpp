#pragma once
// Loads a glTF 2.0 scene (.gltf or .glb) into the scene model, refusing anything volshadow
// cannot render faithfully. See engine/scene/README.md for the conventions and the full list
// of refusals.
//
// Every failure throws vs::Error with a message that starts with the file name, then names the
// field (JSON-pointer-ish, e.g. "nodes[3].extensions.KHR_lights_punctual.light") and says what
// is wrong. Bad input never crashes: counts are checked against byte lengths before anything is
// allocated, and every accessor read is bounds-checked here rather than trusted to tinygltf.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include "scene/scene.hpp"

namespace vs::scene {

/// Caps that keep a hostile or broken file from exhausting memory. Checked before reading or
/// allocating.
struct LoadLimits {
    uint64_t maxFileBytes = 256ull << 20;    ///< the .gltf/.glb itself
    uint64_t maxBufferBytes = 256ull << 20;  ///< all buffers' byteLength together
    /// Each encoded image (file, data URI or buffer view), and all decoded images together
    /// (width * height * 4 channels * bytes per channel).
    uint64_t maxImageBytes = 64ull << 20;
    uint32_t maxImageSide = 4096;        ///< width and height of every image
    uint64_t maxTriangles = 4'000'000;   ///< after flattening every mesh instance
    uint64_t maxVertices = 12'000'000;   ///< after flattening every mesh instance
    uint64_t maxJsonValues = 8'000'000;  ///< JSON values (objects, arrays, scalars) in the file
};

/// A KHR_lights_punctual light where the file places it.
struct PlacedLight {
    Light light;
    int node = -1;            ///< the glTF node that carries it
    uint32_t definition = 0;  ///< its index in extensions.KHR_lights_punctual.lights
};

/// Everything a file holds, before the camera and the light are settled
/// (scene/scene_completion.hpp decides them for files that have none, or several lights).
struct SceneFile {
    /// Loaded and validated. Its camera is the file's when hasCamera, else a Camera{}
    /// placeholder; its light is lights[0] when there is one, else a Light{} placeholder.
    Scene scene;
    bool hasCamera = false;
    /// Every light of the default scene, in traversal order (depth-first, document order; a
    /// light definition used by two nodes is two lights), each validated.
    std::vector<PlacedLight> lights;
    int sceneIndex = 0;  ///< the glTF scene loaded (`scene`, or 0), for messages
};

/// Loads `file` without requiring a camera or a light. External buffers and images resolve
/// relative to the file's folder.
SceneFile loadSceneFile(const std::filesystem::path& file, const LoadLimits& limits = {});

/// Loads a file from bytes in memory (a .glb when they start with the magic "glTF", otherwise
/// .gltf JSON). `nameForMessages` starts every error message and becomes Scene::source.
/// External URIs resolve inside `baseDir`; with an empty `baseDir` they are refused.
SceneFile loadSceneFileFromMemory(std::span<const std::byte> bytes,
                                  std::string_view nameForMessages,
                                  const std::filesystem::path& baseDir,
                                  const LoadLimits& limits = {});

/// loadSceneFile, then the file's own camera and first light, refusing a file without either
/// ("no camera: ...", "no light: ..."): for scenes made for volshadow (tests, benchmarks).
Scene loadScene(const std::filesystem::path& file, const LoadLimits& limits = {});
/// loadSceneFileFromMemory, then the same requirement as loadScene.
Scene loadSceneFromMemory(std::span<const std::byte> bytes, std::string_view nameForMessages,
                          const std::filesystem::path& baseDir, const LoadLimits& limits = {});

}  // namespace vs::scene
