#pragma once
// Internal to the glTF loader (engine/scene/gltf_*.cpp): the state one load shares between its
// stages, and the stages themselves. Nothing outside the loader includes this header.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <tiny_gltf.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/scene.hpp"
#include "scene/scene_validation.hpp"

namespace vs::scene::gltf {

using Json = nlohmann::json;

/// A file that the pre-scan allowed tinygltf to read, with the size it must have.
struct AllowedFile {
    uint64_t bytes = 0;
    std::string field;  ///< "buffers[1].uri", for messages
};

struct Context {
    std::string name;               ///< starts every message
    std::filesystem::path baseDir;  ///< absolute and normalised, or empty: no external files
    LoadLimits limits;
    Json json;  ///< our own parse of the document: extensions and presence checks read it
    tinygltf::Model model;

    /// Filled by the pre-scan; tinygltf's file-system callbacks refuse everything else.
    std::map<std::string, AllowedFile> allowedFiles;
    /// The first problem a tinygltf callback ran into; it beats tinygltf's own wording.
    std::string callbackProblem;
    uint64_t decodedImageBytes = 0;

    /// glTF image index -> Scene::textures index, so that an image used twice is loaded once.
    std::map<int, uint32_t> sceneTextureOfImage;

    template <typename... Args>
    [[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) const {
        vs::fail("{}: {}", name, fmt::format(format, std::forward<Args>(args)...));
    }
};

/// File-provided text for a message: control bytes escaped, long text cut, in double quotes.
std::string quoteForMessage(std::string_view text);

/// The key under which a path is looked up in Context::allowedFiles.
std::string fileKey(const std::filesystem::path& path);

// --- Container and JSON (gltf_glb.cpp, gltf_json.cpp) ---

struct GlbChunks {
    std::span<const std::byte> json;
    std::optional<std::span<const std::byte>> bin;
};

bool isGlb(std::span<const std::byte> bytes);
/// Splits a .glb into its JSON and BIN chunks, refusing anything tinygltf would misread.
GlbChunks splitGlb(const Context& ctx, std::span<const std::byte> bytes);

/// Parses JSON strictly, naming the JSON path of a syntax error and capping nesting depth and
/// the number of values before anything deep or large is built.
Json parseJson(const Context& ctx, std::span<const std::byte> text);

/// Member `key` of object `obj`, or nullptr when absent (or when obj is not an object).
const Json* member(const Json& obj, std::string_view key);
/// The value must be a number; finite by construction (the parser refuses overflow).
double number(const Context& ctx, const Json& value, std::string_view field);
/// The value must be a non-negative integer.
uint64_t index(const Context& ctx, const Json& value, std::string_view field);
/// The value must be an array of three numbers.
glm::dvec3 vec3(const Context& ctx, const Json& value, std::string_view field);
const Json& object(const Context& ctx, const Json& value, std::string_view field);

// --- Resources: URIs, sizes and tinygltf's callbacks (gltf_uris.cpp, gltf_fs.cpp) ---

/// Checks buffers, bufferViews and images in the JSON before tinygltf reads any of them:
/// URI rules, declared sizes against real sizes, caps. Fills ctx.allowedFiles. `glbBinBytes`
/// is the size of a .glb's BIN chunk, if it has one.
void scanResources(Context& ctx, bool glb, std::optional<uint64_t> glbBinBytes);

/// The URI as tinygltf will decode it (%XX and '+').
std::string urlDecode(std::string_view uri);
/// The data-URI prefixes tinygltf decodes ("data:<mime>;base64,"), or nullopt.
std::optional<std::size_t> dataUriPayloadOffset(std::string_view uri);
/// How many bytes tinygltf's base64 decoder produces from this payload.
uint64_t base64DecodedBytes(std::string_view payload);

/// Installs the file-system callbacks and the image loader that enforce ctx's rules.
void installCallbacks(tinygltf::TinyGLTF& loader, Context& ctx);

struct ImageHeader {
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t bytesPerChannel = 1;
};
/// Reads width and height from a PNG or JPEG header without decoding; nullopt otherwise.
std::optional<ImageHeader> probeImageHeader(std::span<const unsigned char> bytes);

// --- The scene (gltf_nodes.cpp, gltf_camera.cpp, gltf_lights.cpp, gltf_medium.cpp, ...) ---

struct NodeInstance {
    int node = -1;
    glm::dmat4 world{1.0};
};

/// Where a node sits and looks: position, unit -Z (forward) and unit +Y made orthogonal to it.
/// nullopt when a zero scale (or shear) leaves no direction.
struct NodeFrame {
    glm::dvec3 position{0.0};
    glm::dvec3 forward{0.0, 0.0, -1.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
};
std::optional<NodeFrame> nodeFrame(const glm::dmat4& world);

/// Index of the scene to load: `scene`, or 0.
int defaultSceneIndex(const Context& ctx);
/// Every node of the default scene, depth-first in document order, with its world transform.
/// Refuses cycles, nodes with two parents, out-of-range indices and non-finite transforms.
std::vector<NodeInstance> traverseDefaultScene(const Context& ctx);

/// The first visited node's perspective camera, or nullopt when no node has one.
std::optional<Camera> extractCamera(const Context& ctx, const std::vector<NodeInstance>& instances);
/// Every light in traversal order, with their projector textures (loaded into scene.textures).
std::vector<PlacedLight> extractLights(Context& ctx, const std::vector<NodeInstance>& instances,
                                       Scene& scene);
std::optional<Medium> extractMedium(const Context& ctx);
/// Materials (and their base-colour textures) in glTF order.
void extractMaterials(Context& ctx, Scene& scene);
/// Scene::textures index for glTF texture `textureIndex`, loading its image on first use.
uint32_t sceneTexture(Context& ctx, Scene& scene, int textureIndex, std::string_view field);
/// Flattens every mesh instance into world space.
void extractGeometry(const Context& ctx, const std::vector<NodeInstance>& instances, Scene& scene);

// --- Accessors (gltf_accessors.cpp) ---

enum class AccessorUse { Position, Normal, Texcoord, Indices };

/// Reads an accessor after checking its index, type, component type and that every element
/// lies inside its buffer view and buffer. `usage` names the referring field for messages.
std::vector<glm::dvec3> readVec3(const Context& ctx, int accessor, AccessorUse use,
                                 std::string_view usage);
std::vector<glm::dvec2> readTexcoords(const Context& ctx, int accessor, std::string_view usage);
std::vector<uint32_t> readIndices(const Context& ctx, int accessor, std::string_view usage);
/// The element count of an accessor after the same checks as a read, without reading (so that
/// caps can be applied before anything is allocated).
uint64_t accessorCount(const Context& ctx, int accessor, AccessorUse use, std::string_view usage);

}  // namespace vs::scene::gltf
