#include "gltf_writer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <tiny_gltf.h>
#include <glm/gtc/quaternion.hpp>

#include "textures.hpp"

namespace vs::scenegen {
namespace {

// glTF enums (the spec's numeric values; tinygltf's macros would do, but these read better).
constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kLinear = 9729;
constexpr int kClampToEdge = 33071;

/// Rounds a unit quaternion's components finely enough that it stays unit to 1e-8 (the
/// validator checks), and coarsely enough that libm's last bits never show.
double roundFine(double x) {
    const double q = std::round(x * 1.0e9) / 1.0e9;
    return q == 0.0 ? 0.0 : q;
}

/// Node rotation (glTF [x, y, z, w]) that turns local -Z towards `forward` with local +Y as
/// close to `upHint` as possible.
std::vector<double> lookRotation(const glm::dvec3& forward, const glm::dvec3& upHint) {
    const glm::dvec3 f = glm::normalize(forward);
    glm::dvec3 right = glm::cross(f, upHint);
    if (glm::length(right) < 1e-9) {
        throw std::runtime_error("look direction parallel to its up hint");
    }
    right = glm::normalize(right);
    const glm::dvec3 up = glm::cross(right, f);
    glm::dquat q = glm::quat_cast(glm::dmat3(right, up, -f));
    q = glm::normalize(q);
    if (q.w < 0.0) {
        q = -q;  // one canonical sign of the two equivalent quaternions
    }
    return {roundFine(q.x), roundFine(q.y), roundFine(q.z), roundFine(q.w)};
}

std::vector<double> toVector(const glm::dvec3& v) {
    return {quantize(v.x), quantize(v.y), quantize(v.z)};
}

tinygltf::Value numberArray(const glm::dvec3& v) {
    return tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(quantize(v.x)),
                                                  tinygltf::Value(quantize(v.y)),
                                                  tinygltf::Value(quantize(v.z))});
}

/// Packs every accessor's data into the model's single buffer.
class BufferPacker {
public:
    explicit BufferPacker(tinygltf::Model& model) : model_(model) {}

    int addView(const void* data, size_t bytes, int target) {
        // Every accessor here has 2- or 4-byte components; 4-byte view offsets satisfy both.
        while (bytes_.size() % 4 != 0) {
            bytes_.push_back(0);
        }
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = bytes_.size();
        view.byteLength = bytes;
        view.target = target;
        const auto* p = static_cast<const uint8_t*>(data);
        bytes_.insert(bytes_.end(), p, p + bytes);
        model_.bufferViews.push_back(view);
        return static_cast<int>(model_.bufferViews.size() - 1);
    }

    template <int N>
    int addFloatAccessor(const std::vector<glm::vec<N, float>>& values, bool withBounds) {
        tinygltf::Accessor a;
        a.bufferView = addView(values.data(), values.size() * sizeof(values[0]), kArrayBuffer);
        a.componentType = kFloat;
        a.count = values.size();
        a.type = N == 2 ? TINYGLTF_TYPE_VEC2 : TINYGLTF_TYPE_VEC3;
        if (withBounds) {
            // POSITION needs exact float bounds; the validator recomputes them.
            glm::vec<N, float> lo = values.front(), hi = values.front();
            for (const auto& v : values) {
                lo = glm::min(lo, v);
                hi = glm::max(hi, v);
            }
            for (int i = 0; i < N; ++i) {
                a.minValues.push_back(lo[i]);
                a.maxValues.push_back(hi[i]);
            }
        }
        model_.accessors.push_back(a);
        return static_cast<int>(model_.accessors.size() - 1);
    }

    int addIndexAccessor(const std::vector<uint32_t>& indices, size_t vertexCount) {
        tinygltf::Accessor a;
        if (vertexCount <= 65535) {
            std::vector<uint16_t> narrow(indices.begin(), indices.end());
            a.bufferView =
                addView(narrow.data(), narrow.size() * sizeof(uint16_t), kElementArrayBuffer);
            a.componentType = kUnsignedShort;
        } else {
            a.bufferView =
                addView(indices.data(), indices.size() * sizeof(uint32_t), kElementArrayBuffer);
            a.componentType = kUnsignedInt;
        }
        a.count = indices.size();
        a.type = TINYGLTF_TYPE_SCALAR;
        model_.accessors.push_back(a);
        return static_cast<int>(model_.accessors.size() - 1);
    }

    void finish() {
        if (bytes_.empty()) {
            return;
        }
        tinygltf::Buffer buffer;
        buffer.data = bytes_;
        model_.buffers.push_back(buffer);
    }

private:
    tinygltf::Model& model_;
    std::vector<uint8_t> bytes_;
};

const char* lightTypeName(LightKind kind) {
    switch (kind) {
        case LightKind::Point:
            return "point";
        case LightKind::Spot:
            return "spot";
        case LightKind::Directional:
            return "directional";
    }
    return "point";
}

}  // namespace

std::string base64(const std::vector<uint8_t>& bytes) {
    static constexpr char kAlphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const size_t n = std::min<size_t>(3, bytes.size() - i);
        uint32_t chunk = uint32_t(bytes[i]) << 16;
        if (n > 1) {
            chunk |= uint32_t(bytes[i + 1]) << 8;
        }
        if (n > 2) {
            chunk |= uint32_t(bytes[i + 2]);
        }
        out += kAlphabet[(chunk >> 18) & 63];
        out += kAlphabet[(chunk >> 12) & 63];
        out += n > 1 ? kAlphabet[(chunk >> 6) & 63] : '=';
        out += n > 2 ? kAlphabet[chunk & 63] : '=';
    }
    return out;
}

std::string toGltf(const SceneDesc& scene) {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "volshadow-scenegen (tools/scenegen)";

    // Node 0 is the camera and node 1 the light: the loader takes the first of each in
    // depth-first order, and keeping them first and at the root makes that unambiguous.
    tinygltf::Camera camera;
    camera.type = "perspective";
    camera.name = "camera";
    camera.perspective.yfov = scene.camera.yfov;
    camera.perspective.znear = scene.camera.znear;
    camera.perspective.zfar = scene.camera.zfar;
    model.cameras.push_back(camera);

    tinygltf::Node cameraNode;
    cameraNode.name = "camera";
    cameraNode.camera = 0;
    cameraNode.translation = toVector(scene.camera.eye);
    cameraNode.rotation = lookRotation(scene.camera.target - scene.camera.eye, scene.camera.up);
    model.nodes.push_back(cameraNode);

    const LightDesc& ld = scene.light;
    tinygltf::Light light;
    light.name = "light";
    light.type = lightTypeName(ld.kind);
    light.color = {ld.color.r, ld.color.g, ld.color.b};
    light.intensity = ld.intensity;
    if (ld.kind == LightKind::Spot) {
        light.spot.innerConeAngle = ld.innerConeAngle;
        light.spot.outerConeAngle = ld.outerConeAngle;
    }
    model.lights.push_back(light);

    tinygltf::Node lightNode;
    lightNode.name = "light";
    lightNode.translation = toVector(ld.position);
    if (ld.kind != LightKind::Point) {
        lightNode.rotation = lookRotation(ld.target - ld.position, ld.up);
    }
    lightNode.extensions["KHR_lights_punctual"] =
        tinygltf::Value(tinygltf::Value::Object{{"light", tinygltf::Value(0)}});
    if (ld.texture) {
        lightNode.extensions["VOLSHADOW_light_texture"] = tinygltf::Value(
            tinygltf::Value::Object{{"texture", tinygltf::Value(static_cast<int>(*ld.texture))}});
    }
    model.nodes.push_back(lightNode);

    // Textures: one image and one sampler each, PNG bytes inline.
    for (const TextureDesc& t : scene.textures) {
        tinygltf::Image image;
        image.name = t.name;
        image.uri = "data:image/png;base64," + base64(encodePng(t));
        model.images.push_back(image);

        tinygltf::Sampler sampler;
        sampler.magFilter = kLinear;
        sampler.minFilter = kLinear;
        sampler.wrapS = sampler.wrapT = kClampToEdge;
        model.samplers.push_back(sampler);

        tinygltf::Texture texture;
        texture.name = t.name;
        texture.source = static_cast<int>(model.images.size() - 1);
        texture.sampler = static_cast<int>(model.samplers.size() - 1);
        model.textures.push_back(texture);
    }

    BufferPacker packer(model);
    std::vector<int> materialOfSurface(scene.surfaces.size(), -1);
    for (size_t index = 0; index < scene.surfaces.size(); ++index) {
        const SurfaceDesc& s = scene.surfaces[index];
        if (s.mesh.empty()) {
            continue;
        }
        if (s.sharedMaterial) {
            if (*s.sharedMaterial >= index || materialOfSurface[*s.sharedMaterial] < 0) {
                throw std::runtime_error(s.name + ": sharedMaterial names no earlier surface");
            }
            materialOfSurface[index] = materialOfSurface[*s.sharedMaterial];
        } else {
            tinygltf::Material material;
            material.name = s.name;
            material.pbrMetallicRoughness.baseColorFactor = {s.baseColor.r, s.baseColor.g,
                                                             s.baseColor.b, s.baseColor.a};
            // Diffuse only: volshadow shades Lambertian surfaces, and these values make other
            // viewers agree with it.
            material.pbrMetallicRoughness.metallicFactor = 0.0;
            material.pbrMetallicRoughness.roughnessFactor = 1.0;
            if (s.baseColorTexture) {
                material.pbrMetallicRoughness.baseColorTexture.index =
                    static_cast<int>(*s.baseColorTexture);
            }
            material.doubleSided = s.doubleSided;
            model.materials.push_back(material);
            materialOfSurface[index] = static_cast<int>(model.materials.size() - 1);
        }

        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_TRIANGLES;
        primitive.material = materialOfSurface[index];
        primitive.attributes["POSITION"] = packer.addFloatAccessor(s.mesh.positions(), true);
        primitive.attributes["NORMAL"] = packer.addFloatAccessor(s.mesh.normals(), false);
        if (scene.surfaces[s.sharedMaterial.value_or(index)].baseColorTexture) {
            primitive.attributes["TEXCOORD_0"] = packer.addFloatAccessor(s.mesh.uvs(), false);
        }
        primitive.indices = packer.addIndexAccessor(s.mesh.indices(), s.mesh.positions().size());

        tinygltf::Mesh mesh;
        mesh.name = s.name;
        mesh.primitives.push_back(primitive);
        model.meshes.push_back(mesh);

        tinygltf::Node node;
        node.name = s.name;
        node.mesh = static_cast<int>(model.meshes.size() - 1);
        model.nodes.push_back(node);
    }
    packer.finish();

    tinygltf::Scene gltfScene;
    gltfScene.name = scene.fileName;
    for (size_t i = 0; i < model.nodes.size(); ++i) {
        gltfScene.nodes.push_back(static_cast<int>(i));
    }
    model.scenes.push_back(gltfScene);
    model.defaultScene = 0;

    model.extensionsUsed.push_back("KHR_lights_punctual");
    if (scene.medium) {
        const MediumDesc& m = *scene.medium;
        model.extensions["VOLSHADOW_medium"] =
            tinygltf::Value(tinygltf::Value::Object{{"sigmaS", numberArray(m.sigmaS)},
                                                    {"sigmaA", numberArray(m.sigmaA)},
                                                    {"g", tinygltf::Value(m.g)}});
        model.extensionsUsed.push_back("VOLSHADOW_medium");
    }
    if (ld.texture) {
        model.extensionsUsed.push_back("VOLSHADOW_light_texture");
    }

    tinygltf::TinyGLTF writer;
    // Images already carry their data: URIs; without a writer callback tinygltf keeps them.
    writer.SetImageWriter(nullptr, nullptr);
    std::ostringstream out;
    if (!writer.WriteGltfSceneToStream(&model, out, true, false)) {
        throw std::runtime_error("tinygltf could not serialise " + scene.fileName);
    }
    return out.str();
}

}  // namespace vs::scenegen
