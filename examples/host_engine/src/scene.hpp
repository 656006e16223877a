#pragma once
// The engine's scene: world-space triangles with a diffuse colour, the camera, the one light
// and the medium, read from a glTF file in the form volshadow's scenes use (scenes/README.md:
// KHR_lights_punctual, the root extension VOLSHADOW_medium), so the same file feeds
// `volshadow render`.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace host {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 albedo;  ///< the material's baseColorFactor (textures are not read)
};

struct Camera {
    glm::dmat4 cameraToWorld{1.0};  ///< looks down its -Z, +Y up
    double yfov = 0.8;
    double znear = 0.1;
    double zfar = 100.0;  ///< finite: the medium ends there
};

enum class LightKind { Point, Spot };

struct Light {
    LightKind kind = LightKind::Point;
    glm::dvec3 position{0.0};
    glm::dvec3 direction{0, 0, -1};  ///< spot: the node's -Z
    glm::dvec3 up{0, 1, 0};          ///< spot: the node's +Y
    glm::dvec3 intensity{1.0};       ///< intensity x color
    double innerConeAngle = 0.0;
    double outerConeAngle = 0.785398;
};

struct Medium {
    glm::dvec3 sigmaS{0.0};
    glm::dvec3 sigmaA{0.0};
    double g = 0.0;
};

struct Scene {
    std::string path;
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    Camera camera;
    Light light;
    std::optional<Medium> medium;
    glm::dvec3 boundsMin{0.0};
    glm::dvec3 boundsMax{0.0};
};

/// Reads `path` (.gltf or .glb). Throws host::Failure naming the file and the field.
Scene loadScene(const std::string& path);

}  // namespace host
