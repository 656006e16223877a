#include "scene/scene_validation.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"

namespace vs::scene {

namespace {

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Unit vectors in the scene model are computed in double precision; the slack only absorbs
// rounding, not sloppy input.
constexpr double kUnitSlack = 1e-6;

Problem unitProblem(const glm::dvec3& v) {
    if (auto p = directionProblem(v)) {
        return p;
    }
    if (std::abs(glm::length(v) - 1.0) > kUnitSlack) {
        return fmt::format("must be a unit vector (length is {})", glm::length(v));
    }
    return std::nullopt;
}

template <typename Value>
void check(std::string_view source, std::string_view field, const Value& value,
           const Problem& problem) {
    if (problem) {
        if constexpr (std::is_same_v<Value, glm::dvec3>) {
            fail("{}: {} = {}: {}", source, field, formatVec3(value), *problem);
        } else {
            fail("{}: {} = {}: {}", source, field, value, *problem);
        }
    }
}

void validateTextures(const Scene& scene) {
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        const Texture& t = scene.textures[i];
        if (t.width == 0 || t.height == 0 || t.rgba.size() != std::size_t{t.width} * t.height * 4) {
            fail("{}: textures[{}] ({}): {}x{} texels but {} floats (needs width*height*4)",
                 scene.source, i, t.name, t.width, t.height, t.rgba.size());
        }
        for (std::size_t k = 0; k < t.rgba.size(); ++k) {
            if (!std::isfinite(t.rgba[k])) {
                fail("{}: textures[{}] ({}): texel {} is not finite", scene.source, i, t.name,
                     k / 4);
            }
        }
    }
}

void validateMaterials(const Scene& scene) {
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& m = scene.materials[i];
        for (int c = 0; c < 4; ++c) {
            if (!std::isfinite(m.baseColor[c]) || m.baseColor[c] < 0.0f) {
                fail("{}: materials[{}].baseColor[{}] = {}: must be finite and >= 0", scene.source,
                     i, c, m.baseColor[c]);
            }
        }
        if (m.baseColorTexture && *m.baseColorTexture >= scene.textures.size()) {
            fail("{}: materials[{}].baseColorTexture = {}: out of range ({} textures)",
                 scene.source, i, *m.baseColorTexture, scene.textures.size());
        }
    }
}

void validateGeometry(const Scene& scene) {
    for (std::size_t i = 0; i < scene.vertices.size(); ++i) {
        const Vertex& v = scene.vertices[i];
        if (!finite(v.position) || !finite(v.normal) || !std::isfinite(v.uv.x) ||
            !std::isfinite(v.uv.y)) {
            fail("{}: vertices[{}]: position, normal or uv is not finite", scene.source, i);
        }
    }
    if (scene.indices.size() % 3 != 0) {
        fail("{}: indices: {} indices is not a whole number of triangles", scene.source,
             scene.indices.size());
    }
    for (std::size_t i = 0; i < scene.indices.size(); ++i) {
        if (scene.indices[i] >= scene.vertices.size()) {
            fail("{}: indices[{}] = {}: out of range ({} vertices)", scene.source, i,
                 scene.indices[i], scene.vertices.size());
        }
    }
    for (std::size_t i = 0; i < scene.draws.size(); ++i) {
        const DrawRange& d = scene.draws[i];
        if (uint64_t{d.firstIndex} + d.indexCount > scene.indices.size() || d.indexCount % 3 != 0) {
            fail("{}: draws[{}]: indices [{}, {}) are not whole triangles inside the {} indices",
                 scene.source, i, d.firstIndex, uint64_t{d.firstIndex} + d.indexCount,
                 scene.indices.size());
        }
        if (d.material >= scene.materials.size()) {
            fail("{}: draws[{}].material = {}: out of range ({} materials)", scene.source, i,
                 d.material, scene.materials.size());
        }
    }
    if (!scene.bounds.empty && (!finite(scene.bounds.min) || !finite(scene.bounds.max))) {
        fail("{}: bounds are not finite", scene.source);
    }
}

}  // namespace

Problem finiteProblem(double value) {
    if (!std::isfinite(value)) {
        return std::string("must be finite");
    }
    return std::nullopt;
}

Problem positionProblem(const glm::dvec3& p) {
    if (!finite(p)) {
        return std::string("must be finite");
    }
    return std::nullopt;
}

Problem directionProblem(const glm::dvec3& d) {
    if (!finite(d)) {
        return std::string("must be finite");
    }
    if (glm::length(d) == 0.0) {
        return std::string("must be non-zero");
    }
    return std::nullopt;
}

Problem yfovProblem(double yfov) {
    if (!std::isfinite(yfov) || yfov <= 0.0 || yfov >= std::numbers::pi) {
        return std::string("yfov must be > 0 and < pi (radians)");
    }
    return std::nullopt;
}

Problem znearProblem(double znear) {
    if (!std::isfinite(znear) || znear <= 0.0) {
        return std::string("znear must be finite and > 0");
    }
    return std::nullopt;
}

Problem zfarProblem(double znear, double zfar) {
    if (!std::isfinite(zfar)) {
        return std::string("zfar must be finite (volshadow needs a finite far plane)");
    }
    if (zfar <= znear) {
        return fmt::format("zfar must be > znear ({})", znear);
    }
    return std::nullopt;
}

Problem phaseGProblem(double g) {
    if (!std::isfinite(g) || std::abs(g) >= 1.0) {
        return std::string("|g| must be < 1");
    }
    return std::nullopt;
}

Problem nonNegativeProblem(const glm::dvec3& v, std::string_view what) {
    if (!finite(v)) {
        return fmt::format("{} must be finite", what);
    }
    if (v.x < 0.0 || v.y < 0.0 || v.z < 0.0) {
        return fmt::format("{} must be >= 0 in every channel", what);
    }
    return std::nullopt;
}

Problem spotConeProblem(double inner, double outer) {
    if (!std::isfinite(inner) || !std::isfinite(outer) || inner < 0.0 || inner >= outer ||
        outer > std::numbers::pi / 2) {
        return fmt::format(
            "cone angles must satisfy 0 <= innerConeAngle < outerConeAngle <= pi/2 "
            "(inner {}, outer {})",
            inner, outer);
    }
    return std::nullopt;
}

std::string formatVec3(const glm::dvec3& v) {
    return fmt::format("{},{},{}", v.x, v.y, v.z);
}

void validateCamera(const Camera& camera, std::string_view source) {
    check(source, "camera.position", camera.position, positionProblem(camera.position));
    check(source, "camera.forward", camera.forward, unitProblem(camera.forward));
    check(source, "camera.up", camera.up, unitProblem(camera.up));
    if (std::abs(glm::dot(camera.forward, camera.up)) > kUnitSlack) {
        fail("{}: camera.up = {}: must be orthogonal to camera.forward ({})", source,
             formatVec3(camera.up), formatVec3(camera.forward));
    }
    check(source, "camera.yfov", camera.yfov, yfovProblem(camera.yfov));
    check(source, "camera.znear", camera.znear, znearProblem(camera.znear));
    check(source, "camera.zfar", camera.zfar, zfarProblem(camera.znear, camera.zfar));
}

void validateLight(const Light& light, std::size_t textureCount, std::string_view source) {
    check(source, "light.position", light.position, positionProblem(light.position));
    check(source, "light.direction", light.direction, unitProblem(light.direction));
    check(source, "light.up", light.up, unitProblem(light.up));
    check(source, "light.intensity", light.intensity,
          nonNegativeProblem(light.intensity, "intensity"));
    if (light.type == LightType::Spot) {
        check(source, "light.outerConeAngle", light.outerConeAngle,
              spotConeProblem(light.innerConeAngle, light.outerConeAngle));
    }
    if (light.texture) {
        if (light.type != LightType::Spot) {
            fail("{}: light.texture: only spot lights take a projector texture", source);
        }
        if (*light.texture >= textureCount) {
            fail("{}: light.texture = {}: out of range ({} textures)", source, *light.texture,
                 textureCount);
        }
    }
}

void validateMedium(const Medium& medium, std::string_view source) {
    check(source, "medium.sigmaS", medium.sigmaS, nonNegativeProblem(medium.sigmaS, "sigmaS"));
    check(source, "medium.sigmaA", medium.sigmaA, nonNegativeProblem(medium.sigmaA, "sigmaA"));
    check(source, "medium.g", medium.g, phaseGProblem(medium.g));
}

void validateScene(const Scene& scene) {
    validateCamera(scene.camera, scene.source);
    validateLight(scene.light, scene.textures.size(), scene.source);
    if (scene.medium) {
        validateMedium(*scene.medium, scene.source);
    }
    validateTextures(scene);
    validateMaterials(scene);
    validateGeometry(scene);
}

}  // namespace vs::scene
