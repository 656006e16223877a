#include "scene/overrides.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "scene/scene_validation.hpp"

namespace vs::scene {

namespace {

std::string flag(std::string_view name, double value) {
    return fmt::format("{} {}", name, value);
}

std::string flag(std::string_view name, const glm::dvec3& value) {
    return fmt::format("{} {}", name, formatVec3(value));
}

/// "--znear 1 --zfar 0.5": the given flags among a group that one rule relates.
std::string flagGroup(
    std::initializer_list<std::pair<std::string_view, std::optional<double>>> list) {
    std::vector<std::string> parts;
    for (const auto& [name, value] : list) {
        if (value) {
            parts.push_back(flag(name, *value));
        }
    }
    return fmt::format("{}", fmt::join(parts, " "));
}

[[noreturn]] void refuse(const Scene& scene, std::string_view flagText, std::string_view problem) {
    if (scene.source.empty()) {
        fail("{}: {}", flagText, problem);
    }
    fail("{}: {} (overriding {})", flagText, problem, scene.source);
}

/// The up vector after re-aiming from `oldForward` to `newForward`: the old up made orthogonal
/// to the new forward. When the new forward is (nearly) the old up, the old forward takes its
/// place, tilted the way the camera tilted, so the frame turns rather than spins.
glm::dvec3 reaimedUp(const glm::dvec3& oldForward, const glm::dvec3& oldUp,
                     const glm::dvec3& newForward) {
    glm::dvec3 up = oldUp - glm::dot(oldUp, newForward) * newForward;
    if (glm::length(up) < 1e-6) {
        const double tilt = glm::dot(newForward, oldUp) > 0.0 ? -1.0 : 1.0;
        up = tilt * oldForward;
        up -= glm::dot(up, newForward) * newForward;
    }
    return glm::normalize(up);
}

void applyMedium(const Scene& scene, const SceneOverrides& o, std::optional<Medium>& medium) {
    if (o.noMedium) {
        if (o.sigmaS || o.sigmaA || o.g) {
            refuse(scene, flags::kNoMedium, "contradicts --sigma-s, --sigma-a and --g");
        }
        medium.reset();
        return;
    }
    if (o.sigmaS) {
        if (auto p = nonNegativeProblem(*o.sigmaS, "sigmaS")) {
            refuse(scene, flag(flags::kSigmaS, *o.sigmaS), *p);
        }
        medium = medium.value_or(Medium{});
        medium->sigmaS = *o.sigmaS;
    }
    if (o.sigmaA) {
        if (auto p = nonNegativeProblem(*o.sigmaA, "sigmaA")) {
            refuse(scene, flag(flags::kSigmaA, *o.sigmaA), *p);
        }
        medium = medium.value_or(Medium{});
        medium->sigmaA = *o.sigmaA;
    }
    if (o.g) {
        if (auto p = phaseGProblem(*o.g)) {
            refuse(scene, flag(flags::kG, *o.g), *p);
        }
        if (!medium) {
            refuse(scene, flag(flags::kG, *o.g),
                   "the scene has no medium; give --sigma-s or --sigma-a as well");
        }
        medium->g = *o.g;
    }
}

void applyLight(const Scene& scene, const SceneOverrides& o, Light& light) {
    if (o.lightPosition) {
        const std::string text = flag(flags::kLightPosition, *o.lightPosition);
        if (light.type == LightType::Directional) {
            refuse(scene, text, "a directional light has no position");
        }
        if (auto p = positionProblem(*o.lightPosition)) {
            refuse(scene, text, *p);
        }
        light.position = *o.lightPosition;
    }
    if (o.lightDirection) {
        if (auto p = directionProblem(*o.lightDirection)) {
            refuse(scene, flag(flags::kLightDirection, *o.lightDirection), *p);
        }
        const glm::dvec3 forward = glm::normalize(*o.lightDirection);
        light.up = reaimedUp(light.direction, light.up, forward);
        light.direction = forward;
    }
    if (o.lightIntensity) {
        if (auto p = nonNegativeProblem(*o.lightIntensity, "intensity")) {
            refuse(scene, flag(flags::kLightIntensity, *o.lightIntensity), *p);
        }
        light.intensity = *o.lightIntensity;
    }
    if (o.spotInner || o.spotOuter) {
        const std::string text =
            flagGroup({{flags::kSpotInner, o.spotInner}, {flags::kSpotOuter, o.spotOuter}});
        if (light.type != LightType::Spot) {
            refuse(scene, text,
                   fmt::format("only spot lights have cone angles (this light is {})",
                               toString(light.type)));
        }
        const double inner = o.spotInner.value_or(light.innerConeAngle);
        const double outer = o.spotOuter.value_or(light.outerConeAngle);
        if (auto p = spotConeProblem(inner, outer)) {
            refuse(scene, text, *p);
        }
        light.innerConeAngle = inner;
        light.outerConeAngle = outer;
    }
}

void applyCamera(const Scene& scene, const SceneOverrides& o, Camera& camera) {
    if (o.cameraPosition) {
        if (auto p = positionProblem(*o.cameraPosition)) {
            refuse(scene, flag(flags::kCameraPosition, *o.cameraPosition), *p);
        }
        camera.position = *o.cameraPosition;
    }
    if (o.cameraTarget) {
        const std::string text = flag(flags::kCameraTarget, *o.cameraTarget);
        if (auto p = positionProblem(*o.cameraTarget)) {
            refuse(scene, text, *p);
        }
        const glm::dvec3 toTarget = *o.cameraTarget - camera.position;
        if (auto p = directionProblem(toTarget)) {
            refuse(scene, text, "the target must differ from the camera position");
        }
        const glm::dvec3 forward = glm::normalize(toTarget);
        camera.up = reaimedUp(camera.forward, camera.up, forward);
        camera.forward = forward;
    }
    if (o.yfov) {
        if (auto p = yfovProblem(*o.yfov)) {
            refuse(scene, flag(flags::kYfov, *o.yfov), *p);
        }
        camera.yfov = *o.yfov;
    }
    if (o.znear || o.zfar) {
        if (o.znear) {
            if (auto p = znearProblem(*o.znear)) {
                refuse(scene, flag(flags::kZnear, *o.znear), *p);
            }
        }
        const double znear = o.znear.value_or(camera.znear);
        const double zfar = o.zfar.value_or(camera.zfar);
        if (auto p = zfarProblem(znear, zfar)) {
            refuse(scene, flagGroup({{flags::kZnear, o.znear}, {flags::kZfar, o.zfar}}), *p);
        }
        camera.znear = znear;
        camera.zfar = zfar;
    }
}

}  // namespace

void applyOverrides(Scene& scene, const SceneOverrides& overrides) {
    // Work on copies so that a refused override leaves the scene as it was.
    Camera camera = scene.camera;
    Light light = scene.light;
    std::optional<Medium> medium = scene.medium;
    applyMedium(scene, overrides, medium);
    applyLight(scene, overrides, light);
    applyCamera(scene, overrides, camera);

    // The same rules a loaded scene passes (validateScene's camera, light and medium parts);
    // the geometry is untouched, so it need not be checked again.
    validateCamera(camera, scene.source);
    validateLight(light, scene.textures.size(), scene.source);
    if (medium) {
        validateMedium(*medium, scene.source);
    }
    scene.camera = camera;
    scene.light = light;
    scene.medium = medium;
}

}  // namespace vs::scene
