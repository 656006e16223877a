// Diffuse materials (baseColorFactor, baseColorTexture) and the textures they and the projector
// light use. Images are decoded by tinygltf's stb loader (through the checked callback in
// gltf_fs.cpp) to 8- or 16-bit RGBA; colour channels are sRGB-encoded in glTF, so they are
// converted to linear float here, alpha is already linear. Samplers are ignored.

#include <array>
#include <cmath>
#include <cstring>

#include "scene/gltf_context.hpp"

namespace vs::scene::gltf {

namespace {

float srgbToLinear(double encoded) {
    return static_cast<float>(encoded <= 0.04045 ? encoded / 12.92
                                                 : std::pow((encoded + 0.055) / 1.055, 2.4));
}

const std::array<float, 256>& srgb8Table() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (std::size_t i = 0; i < t.size(); ++i) {
            t[i] = srgbToLinear(static_cast<double>(i) / 255.0);
        }
        return t;
    }();
    return table;
}

Texture convertImage(const Context& ctx, int imageIndex) {
    const tinygltf::Image& image = ctx.model.images[static_cast<std::size_t>(imageIndex)];
    const std::size_t bytesPerChannel = image.bits == 16 ? 2 : 1;
    if (image.width <= 0 || image.height <= 0 || image.component != 4 ||
        (image.bits != 8 && image.bits != 16) ||
        image.image.size() != static_cast<std::size_t>(image.width) *
                                  static_cast<std::size_t>(image.height) * 4 * bytesPerChannel) {
        ctx.fail("images[{}]: has no usable pixel data (it could not be loaded or decoded)",
                 imageIndex);
    }
    Texture texture;
    texture.name = !image.name.empty()  ? image.name
                   : !image.uri.empty() ? image.uri
                                        : fmt::format("images[{}]", imageIndex);
    texture.width = static_cast<uint32_t>(image.width);
    texture.height = static_cast<uint32_t>(image.height);
    const std::size_t channels = std::size_t{texture.width} * texture.height * 4;
    texture.rgba.resize(channels);
    if (bytesPerChannel == 1) {
        const auto& table = srgb8Table();
        for (std::size_t i = 0; i < channels; ++i) {
            const unsigned char code = image.image[i];
            texture.rgba[i] = i % 4 == 3 ? static_cast<float>(code) / 255.0f : table[code];
        }
    } else {
        for (std::size_t i = 0; i < channels; ++i) {
            uint16_t code = 0;  // stb returns 16-bit samples in host order
            std::memcpy(&code, image.image.data() + 2 * i, sizeof code);
            const double value = static_cast<double>(code) / 65535.0;
            texture.rgba[i] = i % 4 == 3 ? static_cast<float>(value) : srgbToLinear(value);
        }
    }
    return texture;
}

}  // namespace

uint32_t sceneTexture(Context& ctx, Scene& scene, int textureIndex, std::string_view field) {
    const tinygltf::Texture& texture = ctx.model.textures[static_cast<std::size_t>(textureIndex)];
    const int source = texture.source;
    if (source < 0) {
        ctx.fail("textures[{}].source: missing (used by {}); volshadow needs a PNG or JPEG image",
                 textureIndex, field);
    }
    if (static_cast<std::size_t>(source) >= ctx.model.images.size()) {
        ctx.fail("textures[{}].source = {}: out of range ({} images)", textureIndex, source,
                 ctx.model.images.size());
    }
    if (const auto it = ctx.sceneTextureOfImage.find(source); it != ctx.sceneTextureOfImage.end()) {
        return it->second;
    }
    const auto sceneIndex = static_cast<uint32_t>(scene.textures.size());
    scene.textures.push_back(convertImage(ctx, source));
    ctx.sceneTextureOfImage.emplace(source, sceneIndex);
    return sceneIndex;
}

void extractMaterials(Context& ctx, Scene& scene) {
    for (std::size_t i = 0; i < ctx.model.materials.size(); ++i) {
        const auto& pbr = ctx.model.materials[i].pbrMetallicRoughness;
        const std::string field = fmt::format("materials[{}].pbrMetallicRoughness", i);
        Material material;
        // From our parse of the JSON: tinygltf keeps its default when the factor is mistyped.
        const Json* materials = member(ctx.json, "materials");
        const Json* pbrJson = member((*materials)[i], "pbrMetallicRoughness");
        if (const Json* factor = pbrJson ? member(*pbrJson, "baseColorFactor") : nullptr) {
            if (!factor->is_array() || factor->size() != 4) {
                ctx.fail("{}.baseColorFactor: must be an array of 4 numbers", field);
            }
            for (std::size_t c = 0; c < 4; ++c) {
                const std::string component = fmt::format("{}.baseColorFactor[{}]", field, c);
                const double v = number(ctx, (*factor)[c], component);
                if (v < 0.0 || v > 1.0) {
                    ctx.fail("{} = {}: must be in [0, 1]", component, v);
                }
                material.baseColor[static_cast<int>(c)] = static_cast<float>(v);
            }
        }
        const auto& info = pbr.baseColorTexture;
        if (info.index >= 0) {
            const std::string textureField = field + ".baseColorTexture";
            if (static_cast<std::size_t>(info.index) >= ctx.model.textures.size()) {
                ctx.fail("{}.index = {}: out of range ({} textures)", textureField, info.index,
                         ctx.model.textures.size());
            }
            if (info.texCoord != 0) {
                ctx.fail("{}.texCoord = {}: only TEXCOORD_0 is supported", textureField,
                         info.texCoord);
            }
            material.baseColorTexture = sceneTexture(ctx, scene, info.index, textureField);
        }
        scene.materials.push_back(material);
    }
}

}  // namespace vs::scene::gltf
