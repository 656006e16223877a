#pragma once
// Command-line-style changes to a loaded scene (the renderer's and tools' --sigma-s, --g, ...
// flags). The result is checked with the same rules as a loaded scene (scene_validation.hpp);
// errors name the flag and its value, e.g. "--g 1.2: |g| must be < 1".

#include <optional>
#include <string_view>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vs::scene {

struct SceneOverrides {
    std::optional<glm::dvec3> sigmaS, sigmaA;  ///< create a medium when the scene has none
    std::optional<double> g;                   ///< needs a medium (from the scene or sigma*)
    std::optional<glm::dvec3> lightPosition;   ///< point and spot lights only
    /// Re-aims the light; light.up stays as close to its old direction as orthogonality allows.
    std::optional<glm::dvec3> lightDirection;
    std::optional<glm::dvec3> lightIntensity;    ///< I0 (point, spot) or E (directional)
    std::optional<double> spotInner, spotOuter;  ///< radians; spot lights only
    std::optional<glm::dvec3> cameraPosition;
    /// Re-aims the camera at this point (after cameraPosition); camera.up stays as close to its
    /// old direction as orthogonality allows.
    std::optional<glm::dvec3> cameraTarget;
    std::optional<double> yfov, znear, zfar;
    bool noMedium = false;  ///< removes the medium; contradicts sigmaS, sigmaA and g
};

/// The flag names used in messages (and meant for the command line), so that every tool spells
/// them the same way.
namespace flags {
inline constexpr std::string_view kSigmaS = "--sigma-s";
inline constexpr std::string_view kSigmaA = "--sigma-a";
inline constexpr std::string_view kG = "--g";
inline constexpr std::string_view kLightPosition = "--light-position";
inline constexpr std::string_view kLightDirection = "--light-direction";
inline constexpr std::string_view kLightIntensity = "--light-intensity";
inline constexpr std::string_view kSpotInner = "--spot-inner";
inline constexpr std::string_view kSpotOuter = "--spot-outer";
inline constexpr std::string_view kCameraPosition = "--camera-position";
inline constexpr std::string_view kCameraTarget = "--camera-target";
inline constexpr std::string_view kYfov = "--yfov";
inline constexpr std::string_view kZnear = "--znear";
inline constexpr std::string_view kZfar = "--zfar";
inline constexpr std::string_view kNoMedium = "--no-medium";
// Not overrides: they settle the light before the overrides apply (scene_completion.hpp).
inline constexpr std::string_view kLight = "--light";
inline constexpr std::string_view kLightIndex = "--light-index";
}  // namespace flags

/// Applies `overrides` to `scene`, or throws vs::Error naming the offending flag and leaves
/// `scene` unchanged.
void applyOverrides(Scene& scene, const SceneOverrides& overrides);

}  // namespace vs::scene
