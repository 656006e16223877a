#include "reference/closed_form.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "reference/light_model.hpp"

namespace vs::reference {

EpipolarPoint epipolarPoint(double lightDistanceFromEye, double beta, double gamma) {
    const double denom = std::sin(beta + gamma);
    return {lightDistanceFromEye * std::sin(gamma) / denom,
            lightDistanceFromEye * std::sin(beta) / denom, beta + gamma};
}

double subtendedAngle(double lightDistanceFromEye, double cosBeta, double sinBeta, double d) {
    return std::atan2(d * sinBeta, lightDistanceFromEye - d * cosBeta);
}

double subtendedAngleOverHeight(double lightDistanceFromEye, double cosBeta, double sinBeta,
                                double d) {
    const double big = lightDistanceFromEye;
    const double x = big - d * cosBeta;  // the point's offset from the light along l
    const double y = d * sinBeta;
    if (x > 0.0 && y <= 1e-4 * x) {
        // atan(q) / q = 1 - q^2 / 3 + q^4 / 5 - ..., exact to rounding for q <= 1e-4; this is
        // also the beta -> 0 (or pi) limit d / (D (D - d cos beta)).
        const double q = y / x;
        return d / (big * x) * (1.0 - q * q / 3.0);
    }
    if (sinBeta == 0.0) {
        return std::numeric_limits<double>::infinity();  // the ray goes through the light
    }
    return std::atan2(y, x) / (big * sinBeta);
}

namespace {

const scene::Medium& requireMedium(const scene::Scene& scene, const char* what) {
    if (!scene.medium) {
        fail("{}: {} needs a medium", scene.source, what);
    }
    return *scene.medium;
}

}  // namespace

glm::dvec3 thinMediumPointLight(const scene::Scene& scene, const glm::dvec3& origin,
                                const glm::dvec3& dir, double distance) {
    if (scene.light.type != scene::LightType::Point) {
        fail("{}: the thin-medium closed form is for a point light, not {}", scene.source,
             scene::toString(scene.light.type));
    }
    const scene::Medium& medium = requireMedium(scene, "the thin-medium closed form");
    const glm::dvec3 v = glm::normalize(dir);
    const glm::dvec3 toLight = scene.light.position - origin;
    const double big = glm::length(toLight);
    const glm::dvec3 l = toLight / big;
    const double cosBeta = glm::dot(l, v);
    const double sinBeta = glm::length(glm::cross(l, v));
    return medium.sigmaS * scene.light.intensity *
           (subtendedAngleOverHeight(big, cosBeta, sinBeta, distance) / (4.0 * kPi));
}

glm::dvec3 directionalLitStretch(const scene::Scene& scene, const glm::dvec3& dir, double a,
                                 double b) {
    if (scene.light.type != scene::LightType::Directional) {
        fail("{}: the directional closed form needs a directional light, not {}", scene.source,
             scene::toString(scene.light.type));
    }
    const scene::Medium& medium = requireMedium(scene, "the directional closed form");
    const glm::dvec3 v = glm::normalize(dir);
    const double phase =
        henyeyGreenstein(medium.g, scatteringCosine(glm::normalize(scene.light.direction), v));
    const glm::dvec3 sigmaT = medium.sigmaT();
    glm::dvec3 path(0.0);  // integral_a^b exp(-sigma_t s) ds
    for (int c = 0; c < 3; ++c) {
        const double st = sigmaT[c];
        path[c] = st == 0.0 ? b - a : std::exp(-st * a) * -std::expm1(-st * (b - a)) / st;
    }
    return medium.sigmaS * scene.light.intensity * phase * path;
}

glm::dvec3 directionalFullyLit(const scene::Scene& scene, const glm::dvec3& dir, double distance) {
    return directionalLitStretch(scene, dir, 0.0, distance);
}

}  // namespace vs::reference
