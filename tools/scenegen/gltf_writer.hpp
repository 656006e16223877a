#pragma once
// Serialises a SceneDesc to one self-contained glTF 2.0 file (JSON, buffers and images as
// base64 data: URIs), byte-identical for identical input.

#include <string>

#include "scene_desc.hpp"

namespace vs::scenegen {

/// The complete .gltf text. Throws std::runtime_error if tinygltf refuses the model.
std::string toGltf(const SceneDesc& scene);

/// RFC 4648 base64 with padding, as data: URIs need.
std::string base64(const std::vector<uint8_t>& bytes);

}  // namespace vs::scenegen
