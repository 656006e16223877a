#pragma once
// What the generator knows about a scene before it becomes glTF: the camera and light as
// look-at pairs, the medium, and one mesh per material. gltf_writer.cpp turns it into the
// file layout that docs/scenes.md and engine/scene's loader expect.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesh_builder.hpp"

namespace vs::scenegen {

struct CameraDesc {
    glm::dvec3 eye{0.0};
    glm::dvec3 target{0.0, 0.0, -1.0};
    glm::dvec3 up{0.0, 1.0, 0.0};  ///< a hint; the node's +Y is made orthogonal to the view
    double yfov = 0.8;
    double znear = 0.1;
    double zfar = 100.0;
};

enum class LightKind { Point, Spot, Directional };

struct LightDesc {
    LightKind kind = LightKind::Point;
    glm::dvec3 position{0.0};
    glm::dvec3 target{0.0, -1.0, 0.0};  ///< spot/directional: the light travels towards it
    glm::dvec3 up{0.0, 1.0, 0.0};       ///< hint for node +Y, which orients a projector texture
    glm::dvec3 color{1.0};
    double intensity = 1.0;  ///< times color: I0 (point/spot) or E (directional)
    double innerConeAngle = 0.0;
    double outerConeAngle = 0.785398;
    std::optional<uint32_t> texture;  ///< index into SceneDesc::textures (projector)
};

struct MediumDesc {
    glm::dvec3 sigmaS{0.0};
    glm::dvec3 sigmaA{0.0};
    double g = 0.0;
};

/// An RGBA8 image (sRGB-encoded colour, like every glTF colour texture), row 0 at the top.
/// It is sampled linearly and clamped to the edge: projectors must not tile, and
/// volshadow's renderer clamps every texture anyway, so every uv stays in [0, 1].
struct TextureDesc {
    std::string name;
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba;
};

struct SurfaceDesc {
    std::string name;
    glm::dvec4 baseColor{1.0};
    std::optional<uint32_t> baseColorTexture;  ///< index into SceneDesc::textures
    bool doubleSided = false;
    /// Index of an earlier surface whose material this one shares (its own baseColor,
    /// texture and doubleSided are then unused): many nodes of one material, as an IFC or
    /// CAD export writes them. Unset: the surface gets a material of its own.
    std::optional<uint32_t> sharedMaterial;
    MeshBuilder mesh;
};

struct SceneDesc {
    std::string fileName;  ///< e.g. "colonnade.gltf"
    CameraDesc camera;
    LightDesc light;
    std::optional<MediumDesc> medium;
    std::vector<TextureDesc> textures;
    std::vector<SurfaceDesc> surfaces;
};

}  // namespace vs::scenegen
