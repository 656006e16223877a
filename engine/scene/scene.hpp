#pragma once
// The scene model every part of volshadow works from: one camera, one punctual light, an
// optional homogeneous medium, and diffuse triangle geometry flattened into world space.
// Loaded from glTF 2.0 (scene/gltf_loader.hpp); see docs/scenes.md for the conventions.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "volshadow/types.hpp"

namespace vs::scene {

/// Perspective camera looking down its local -Z with +Y up (glTF convention).
struct Camera {
    glm::dvec3 position{0.0};
    glm::dvec3 forward{0.0, 0.0, -1.0};  ///< unit, world space
    glm::dvec3 up{0.0, 1.0, 0.0};        ///< unit, orthogonal to forward
    double yfov = 0.8;                   ///< radians, full vertical field of view
    double znear = 0.1;
    double zfar = 100.0;  ///< rays that meet no surface are integrated to this plane
};

using LightType = volshadow::LightType;
using volshadow::toString;
/// The type named "point", "spot" or "directional" (KHR_lights_punctual's names), or nullopt.
std::optional<LightType> lightTypeNamed(std::string_view name);

struct Light {
    LightType type = LightType::Point;
    glm::dvec3 position{0.0};              ///< point and spot
    glm::dvec3 direction{0.0, 0.0, -1.0};  ///< unit; the direction light travels (node -Z)
    glm::dvec3 up{0.0, 1.0, 0.0};          ///< unit, node +Y: orients a projector texture
    /// Point/spot: radiant intensity I0 = intensity * color (no photometric conversion).
    /// Directional: irradiance E, unattenuated by the medium (extinction acts on camera rays).
    glm::dvec3 intensity{1.0};
    double innerConeAngle = 0.0;                 ///< spot only, radians
    double outerConeAngle = 0.7853981633974483;  ///< spot only, radians, <= pi/2
    std::optional<uint32_t> texture;             ///< index into Scene::textures (projector, spot)
};

/// Homogeneous participating medium, per scene unit. g is Henyey-Greenstein (> 0: forward).
struct Medium {
    glm::dvec3 sigmaS{0.0};
    glm::dvec3 sigmaA{0.0};
    double g = 0.0;
    glm::dvec3 sigmaT() const { return sigmaS + sigmaA; }
};

/// Linear RGBA float texels, row 0 at the top (glTF uv (0,0) is the top-left corner).
struct Texture {
    std::string name;
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> rgba;
};

struct Material {
    glm::vec4 baseColor{1.0f};
    std::optional<uint32_t> baseColorTexture;  ///< index into Scene::textures
};

struct Vertex {
    glm::vec3 position;  ///< world space
    glm::vec3 normal;    ///< world space, unit
    glm::vec2 uv;
};

/// A run of Scene::indices drawn with one material.
struct DrawRange {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    uint32_t material = 0;
};

struct Bounds {
    glm::dvec3 min{0.0};
    glm::dvec3 max{0.0};
    bool empty = true;
};

struct Sphere {
    glm::dvec3 centre{0.0};
    double radius = 1.0;
};

/// The sphere round the box: its centre, and half its diagonal as the radius. Empty bounds, or
/// bounds of a single point, give radius 1 (about the origin, or about that point), so that
/// every rule built on the sphere (framing, default lights, the directional shadow map) has a
/// size to work with.
Sphere boundingSphere(const Bounds& bounds);

/// The box's eight corners; corner i takes max in axis a where bit a of i is set.
std::array<glm::dvec3, 8> corners(const Bounds& bounds);

struct Scene {
    std::string source;  ///< file it came from, for messages
    Camera camera;
    Light light;
    std::optional<Medium> medium;
    std::vector<Texture> textures;
    std::vector<Material> materials;
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;  ///< triangle list into vertices
    std::vector<DrawRange> draws;
    Bounds bounds;  ///< of all geometry

    bool hasGeometry() const { return !indices.empty(); }
};

}  // namespace vs::scene
