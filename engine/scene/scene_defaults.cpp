#include "scene/scene_defaults.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "scene/light_projection.hpp"
#include "scene/scene_validation.hpp"

namespace vs::scene {

namespace {

/// World +Y made orthogonal to the unit `forward`; +Z when forward runs along +-Y.
glm::dvec3 uprightUp(const glm::dvec3& forward) {
    glm::dvec3 up = glm::dvec3(0.0, 1.0, 0.0) - forward.y * forward;
    if (glm::length(up) < 1e-6) {
        up = glm::dvec3(0.0, 0.0, 1.0) - forward.z * forward;
    }
    return glm::normalize(up);
}

}  // namespace

Camera frameBounds(const Bounds& bounds, double aspect) {
    if (!std::isfinite(aspect) || aspect <= 0.0) {
        fail("frameBounds: aspect {}: must be finite and > 0 (image width / height)", aspect);
    }
    const Sphere sphere = boundingSphere(bounds);
    const double tanHalfY = std::tan(0.5 * kFramingYfov);
    const double tanHalfX = aspect * tanHalfY;
    // sin of a half angle from its tangent.
    const double sinHalfY = tanHalfY / std::sqrt(1.0 + tanHalfY * tanHalfY);
    const double sinHalfX = tanHalfX / std::sqrt(1.0 + tanHalfX * tanHalfX);
    const double distance = sphere.radius / std::min(sinHalfY, sinHalfX);

    const glm::dvec3 towardsCamera(0.0, std::sin(kFramingElevation), std::cos(kFramingElevation));
    Camera camera;
    camera.position = sphere.centre + distance * towardsCamera;
    camera.forward = -towardsCamera;
    camera.up = uprightUp(camera.forward);
    camera.yfov = kFramingYfov;
    camera.znear = distance - kFramingDepthSlack * sphere.radius;
    camera.zfar = distance + kFramingDepthSlack * sphere.radius;
    return camera;
}

Light defaultLight(LightType type, const Bounds& bounds, const LightPlacement& placement) {
    if (placement.position) {
        if (auto p = positionProblem(*placement.position)) {
            fail("defaultLight: position {}: {}", formatVec3(*placement.position), *p);
        }
    }
    if (placement.direction) {
        if (auto p = directionProblem(*placement.direction)) {
            fail("defaultLight: direction {}: {}", formatVec3(*placement.direction), *p);
        }
    }
    if (placement.intensity) {
        if (auto p = nonNegativeProblem(*placement.intensity, "intensity")) {
            fail("defaultLight: intensity {}: {}", formatVec3(*placement.intensity), *p);
        }
    }
    const Sphere sphere = boundingSphere(bounds);
    const double reach = kLightDistanceRadii * sphere.radius;
    const glm::dvec3 towardsLight(std::sin(kLightAzimuth) * std::cos(kLightElevation),
                                  std::sin(kLightElevation),
                                  std::cos(kLightAzimuth) * std::cos(kLightElevation));

    Light light;
    light.type = type;
    if (placement.position) {
        light.position = *placement.position;
    } else if (placement.direction) {
        light.position = sphere.centre - reach * glm::normalize(*placement.direction);
    } else {
        light.position = sphere.centre + reach * towardsLight;
    }
    const glm::dvec3 toCentre = sphere.centre - light.position;
    const double distance = glm::length(toCentre);
    if (placement.direction) {
        light.direction = glm::normalize(*placement.direction);
    } else {
        light.direction = distance > 0.0 ? toCentre / distance : -towardsLight;
    }
    light.up = uprightUp(light.direction);

    const double lit = std::max(distance, sphere.radius);
    light.intensity = placement.intensity.value_or(glm::dvec3(
        type == LightType::Directional ? kLightIrradiance : kLightIrradiance * lit * lit));
    if (type == LightType::Spot) {
        const double widestInner = kMaxSpotMapHalfAngle / kSpotOuterOverInner;
        light.innerConeAngle = std::min(std::asin(sphere.radius / lit), widestInner);
        light.outerConeAngle =
            std::min(kSpotOuterOverInner * light.innerConeAngle, kMaxSpotMapHalfAngle);
    }
    return light;
}

Medium defaultFog(const Bounds& bounds) {
    const double sigmaT = kFogOpticalDepth / (2.0 * boundingSphere(bounds).radius);
    Medium medium;
    medium.sigmaS = glm::dvec3(kFogAlbedo * sigmaT);
    medium.sigmaA = glm::dvec3((1.0 - kFogAlbedo) * sigmaT);
    medium.g = kFogG;
    return medium;
}

}  // namespace vs::scene
