#include "scene/scene_completion.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"
#include "scene/overrides.hpp"
#include "scene/scene_validation.hpp"

namespace vs::scene {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

std::string noCamera(const SceneFile& file) {
    return fmt::format("{}: no camera: no node of scenes[{}] has a perspective camera",
                       file.scene.source, file.sceneIndex);
}

std::string noLight(const SceneFile& file) {
    return fmt::format("{}: no light: no node of scenes[{}] has a KHR_lights_punctual light",
                       file.scene.source, file.sceneIndex);
}

/// A vector for a note: four significant digits are enough to recognise a place or a value.
std::string brief(const glm::dvec3& v) {
    return fmt::format("{:.4g},{:.4g},{:.4g}", v.x, v.y, v.z);
}

std::string lightCount(std::size_t count) {
    return fmt::format("{} light{}", count, count == 1 ? "" : "s");
}

std::string framingNote(const Scene& scene) {
    const Sphere sphere = boundingSphere(scene.bounds);
    const Camera& c = scene.camera;
    return fmt::format(
        "{}: no camera: framing the bounds (centre {}, radius {:.4g}) from +Z, {:.0f} degrees "
        "above, at distance {:.4g} (yfov {:.4g}, znear {:.4g}, zfar {:.4g}); {} and {} move it",
        scene.source, brief(sphere.centre), sphere.radius, kFramingElevation * kDegrees,
        glm::length(c.position - sphere.centre), c.yfov, c.znear, c.zfar, flags::kCameraPosition,
        flags::kCameraTarget);
}

std::string addedLightNote(const Scene& scene, std::size_t fileLights) {
    const Light& l = scene.light;
    std::string where =
        l.type == LightType::Directional
            ? fmt::format("travelling along {}", brief(l.direction))
            : fmt::format("at {} aimed along {}", brief(l.position), brief(l.direction));
    std::string note = fmt::format(
        "{}: {} {}: added a {} light {}, {} {}", scene.source, flags::kLight, toString(l.type),
        toString(l.type), where, l.type == LightType::Directional ? "E" : "I0", brief(l.intensity));
    if (l.type == LightType::Spot) {
        note += fmt::format(", cone {:.4g} to {:.4g} rad", l.innerConeAngle, l.outerConeAngle);
    }
    if (fileLights > 0) {
        note += fmt::format("; the file's {} {} not used", lightCount(fileLights),
                            fileLights == 1 ? "is" : "are");
    }
    return note;
}

std::string chosenLightNote(const SceneFile& file, uint32_t index) {
    const PlacedLight& placed = file.lights[index];
    return fmt::format(
        "{}: {}; using light {} (nodes[{}], {}, extensions.KHR_lights_punctual.lights[{}]); "
        "{} N picks another",
        file.scene.source, lightCount(file.lights.size()), index, placed.node,
        toString(placed.light.type), placed.definition, flags::kLightIndex);
}

}  // namespace

CompletedScene completeScene(SceneFile file, const CompletionOptions& options) {
    CompletedScene out;
    Scene& scene = file.scene;
    if (options.addLight && options.lightIndex) {
        fail("{} {}: contradicts {} {} (an added light replaces the file's lights)",
             flags::kLightIndex, *options.lightIndex, flags::kLight, toString(*options.addLight));
    }
    if (options.addLight) {
        // Checked here too, so that the message names the flag rather than defaultLight.
        if (const auto& p = options.placement.position; p && positionProblem(*p)) {
            fail("{} {}: {}", flags::kLightPosition, formatVec3(*p), *positionProblem(*p));
        }
        if (const auto& d = options.placement.direction; d && directionProblem(*d)) {
            fail("{} {}: {}", flags::kLightDirection, formatVec3(*d), *directionProblem(*d));
        }
        if (const auto& i = options.placement.intensity; i && nonNegativeProblem(*i, "intensity")) {
            fail("{} {}: {}", flags::kLightIntensity, formatVec3(*i),
                 *nonNegativeProblem(*i, "intensity"));
        }
        scene.light = defaultLight(*options.addLight, scene.bounds, options.placement);
        out.notes.push_back(addedLightNote(scene, file.lights.size()));
    } else if (file.lights.empty()) {
        fail("{}; add one with {} point|spot|directional", noLight(file), flags::kLight);
    } else {
        const uint32_t index = options.lightIndex.value_or(0);
        if (index >= file.lights.size()) {
            fail("{} {}: out of range: {} has {} (0 to {})", flags::kLightIndex, index,
                 scene.source, lightCount(file.lights.size()), file.lights.size() - 1);
        }
        scene.light = file.lights[index].light;
        if (file.lights.size() > 1) {
            out.notes.push_back(chosenLightNote(file, index));
        }
    }
    if (!file.hasCamera) {
        scene.camera = frameBounds(scene.bounds, options.aspect);
        out.notes.push_back(framingNote(scene));
    }
    validateCamera(scene.camera, scene.source);
    validateLight(scene.light, scene.textures.size(), scene.source);
    out.scene = std::move(scene);
    return out;
}

Scene requireFileCameraAndLight(SceneFile file) {
    if (!file.hasCamera) {
        fail("{}", noCamera(file));
    }
    if (file.lights.empty()) {
        fail("{}", noLight(file));
    }
    return std::move(file.scene);
}

}  // namespace vs::scene
