#include "api/host_light.hpp"

#include <cmath>

#include "api/matrices.hpp"
#include "core/error.hpp"
#include "dx9/profile.hpp"
#include "scene/scene_validation.hpp"

namespace vs::api {

namespace {

using volshadow::LightType;

scene::Light sceneLight(const volshadow::LightInput& in) {
    scene::Light light;
    light.type = in.type;
    light.position = toGlm(in.position);
    light.direction = toGlm(in.direction);
    light.up = toGlm(in.up);
    light.intensity = toGlm(in.intensity);
    light.innerConeAngle = in.innerConeAngle;
    light.outerConeAngle = in.outerConeAngle;
    if (const scene::Problem p = scene::positionProblem(light.position)) {
        failField("light.position", scene::formatVec3(light.position), "{}", *p);
    }
    if (const scene::Problem p = scene::directionProblem(light.direction)) {
        failField("light.direction", scene::formatVec3(light.direction), "{}", *p);
    }
    if (const scene::Problem p = scene::directionProblem(light.up)) {
        failField("light.up", scene::formatVec3(light.up), "{}", *p);
    }
    if (const scene::Problem p = scene::nonNegativeProblem(light.intensity, "intensity")) {
        failField("light.intensity", scene::formatVec3(light.intensity), "{}", *p);
    }
    if (in.type == LightType::Spot) {
        if (const scene::Problem p = scene::spotConeProblem(in.innerConeAngle, in.outerConeAngle)) {
            failField("light.innerConeAngle, light.outerConeAngle",
                      fmt::format("{}, {}", in.innerConeAngle, in.outerConeAngle), "{}", *p);
        }
        if (in.outerConeAngle > scene::kMaxSpotMapHalfAngle) {
            failField("light.outerConeAngle", in.outerConeAngle,
                      "wider than the {} rad a spot shadow map covers",
                      scene::kMaxSpotMapHalfAngle);
        }
    } else if (in.projectorTexture != VK_NULL_HANDLE) {
        failField("light.projectorTexture", "(a view)", "only a spot light carries one");
    }
    light.direction = glm::normalize(light.direction);
    if (in.projectorTexture != VK_NULL_HANDLE) {
        light.texture = 0;  // bound at record time, not an index into a scene's textures
    }
    return light;
}

glm::dvec3 unproject(const glm::dmat4& inverse, double x, double y, double depth) {
    const glm::dvec4 q = inverse * glm::dvec4(x, y, depth, 1.0);
    return glm::dvec3(q) / q.w;
}

bool isSampledDepth(VkFormat format) {
    return dx9::isDepthFormat(format) || format == VK_FORMAT_R32_SFLOAT ||
           format == VK_FORMAT_R16_SFLOAT;
}

// A directional light's layout from the host's orthographic matrix: the same right and up
// axes, the same extent, so that texel centres coincide.
void directionalLayout(const glm::dmat4& m, const glm::dvec3& direction, bool reversed,
                       scene::LightProjection& p) {
    const glm::dvec3 row0 = row3(m, 0);
    const glm::dvec3 row1 = row3(m, 1);
    const glm::dvec3 row2 = row3(m, 2);
    const double width = 1.0 / glm::length(row0);
    const double height = 1.0 / glm::length(row1);
    if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] == 0.0) {
        failField("shadowMap.viewProjection[0]", "(matrix)",
                  "a directional light's map must be orthographic (row 3 = (0, 0, 0, w))");
    }
    if (std::abs(width / height - 1.0) > 1e-3) {
        failField("shadowMap.viewProjection[0]", "(matrix)",
                  "the orthographic map's x and y extents differ ({:.6g} and {:.6g}): volshadow "
                  "keeps square maps",
                  2 * width, 2 * height);
    }
    p.right = glm::normalize(row0);
    p.up = -glm::normalize(row1);
    p.forward = glm::cross(p.up, p.right);
    // Depth grows along the light's travel in either convention's mirror image.
    const double along = glm::dot(glm::normalize(row2), direction) * (reversed ? -1.0 : 1.0);
    if (std::abs(glm::dot(p.forward, direction)) < 1.0 - 1e-4 || along < 1.0 - 1e-4) {
        failField("shadowMap.viewProjection[0]", "(matrix)",
                  "the orthographic map does not look along light.direction");
    }
    p.forward = direction;
    const glm::dmat4 inverse = glm::inverse(m);
    const double nearDepth = reversed ? 1.0 : 0.0;
    p.origin = unproject(inverse, 0.0, 0.0, nearDepth);
    p.radius = width;
    p.depthRange = glm::length(unproject(inverse, 0.0, 0.0, 1.0 - nearDepth) - p.origin);
}

// The depth range of a perspective map: the distance of its far plane (bounded when it has
// none) from the light, for the shadow comparison's absolute bias.
double perspectiveDepthRange(const glm::dmat4& m, const glm::dvec3& position, bool reversed,
                             double fallback) {
    const glm::dvec4 q = glm::inverse(m) * glm::dvec4(0.0, 0.0, reversed ? 0.0 : 1.0, 1.0);
    if (std::abs(q.w) < 1e-12) {
        return fallback;  // an infinite far plane
    }
    const double range = glm::length(glm::dvec3(q) / q.w - position);
    return std::isfinite(range) && range > 0.0 ? range : fallback;
}

}  // namespace

HostLight hostLight(const volshadow::LightInput& light, const volshadow::ShadowMapInput& shadow,
                    double cameraFar) {
    HostLight out;
    out.light = sceneLight(light);
    scene::Scene volume;
    volume.light = out.light;
    out.projection = scene::makeLightProjection(volume);
    out.shadowed = shadow.present;
    if (!shadow.present) {
        return out;
    }
    if (shadow.size < 16 || shadow.size > dx9::kMaxImageSide) {
        failField("shadowMap.size", shadow.size, "must be between 16 and {}", dx9::kMaxImageSide);
    }
    const bool distances = shadow.kind == volshadow::ShadowMapKind::Distance;
    if (distances && shadow.format != VK_FORMAT_R32_SFLOAT) {
        failField("shadowMap.format", int(shadow.format),
                  "ShadowMapKind::Distance takes R32_SFLOAT (distances from the light)");
    }
    if (!distances && !isSampledDepth(shadow.format)) {
        failField("shadowMap.format", int(shadow.format),
                  "takes a depth format (D16, D24, D32) or R32_SFLOAT/R16_SFLOAT holding depth");
    }
    const bool reversed = shadow.convention == volshadow::DepthConvention::Reversed;
    const uint32_t layers = light.type == LightType::Point ? 6 : 1;
    for (uint32_t k = 0; k < layers; ++k) {
        const std::string field = fmt::format("shadowMap.viewProjection[{}]", k);
        requireFinite(shadow.viewProjection[k], field);
        const glm::dmat4 m = toGlm(shadow.viewProjection[k]);
        if (std::abs(glm::determinant(m)) < 1e-30) {
            failField(field, "(matrix)", "is singular");
        }
        out.shadow.viewProjection[k] = glm::mat4(m);
        out.shadow.inverseViewProjection[k] = glm::mat4(glm::inverse(m));
    }
    const glm::dmat4 first = toGlm(shadow.viewProjection[0]);
    if (light.type == LightType::Directional) {
        directionalLayout(first, out.light.direction, reversed, out.projection);
    } else {
        const double fallback = cameraFar + glm::length(out.light.position);
        out.projection.depthRange =
            perspectiveDepthRange(first, out.light.position, reversed, fallback);
    }
    out.shadow.params =
        glm::vec4(float(layers), reversed ? 0.0f : 1.0f,
                  light.type == LightType::Directional ? 1.0f : 0.0f, distances ? 1.0f : 0.0f);
    out.shadowSize = shadow.size;
    out.layered = layers == 6;
    return out;
}

}  // namespace vs::api
