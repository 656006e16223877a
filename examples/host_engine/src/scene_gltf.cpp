// glTF to host::Scene with tinygltf: the default scene's nodes with their world transforms,
// triangle primitives, the first camera, the first KHR_lights_punctual light (tinygltf 2.7
// parses the lights but keeps a node's reference to one in node.extensions), and the medium
// from the root extension VOLSHADOW_medium.

#include <cctype>
#include <cstring>
#include <functional>
#include <limits>

#include <tiny_gltf.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "check.hpp"
#include "scene.hpp"

namespace host {

namespace {

struct Reader {
    const tinygltf::Model& model;
    const std::string& path;

    [[noreturn]] void fail(const std::string& what) const { host::fail(path + ": " + what); }

    /// The accessor's elements as doubles, `components` per element.
    std::vector<double> read(int index, int components, const std::string& field) const {
        if (index < 0 || size_t(index) >= model.accessors.size()) {
            fail(field + " = " + std::to_string(index) + ": no such accessor");
        }
        const tinygltf::Accessor& a = model.accessors[size_t(index)];
        const std::string where = field + " (accessors[" + std::to_string(index) + "])";
        if (a.sparse.isSparse || a.bufferView < 0) {
            fail(where + ": sparse or buffer-less accessors are not read");
        }
        if (tinygltf::GetNumComponentsInType(uint32_t(a.type)) != components) {
            fail(where + ": expected " + std::to_string(components) + " components");
        }
        const tinygltf::BufferView& view = model.bufferViews.at(size_t(a.bufferView));
        const tinygltf::Buffer& buffer = model.buffers.at(size_t(view.buffer));
        const int size = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
        if (size <= 0) {
            fail(where + ": unknown component type " + std::to_string(a.componentType));
        }
        const size_t stride = view.byteStride ? view.byteStride : size_t(size * components);
        const size_t start = view.byteOffset + a.byteOffset;
        if (a.count > 0 &&
            (start + stride * (a.count - 1) + size_t(size * components) > buffer.data.size() ||
             start + stride * (a.count - 1) + size_t(size * components) >
                 view.byteOffset + view.byteLength)) {
            fail(where + ": reaches past its buffer view");
        }
        std::vector<double> out;
        out.reserve(a.count * size_t(components));
        for (size_t i = 0; i < a.count; ++i) {
            for (int c = 0; c < components; ++c) {
                const unsigned char* p = buffer.data.data() + start + i * stride + size_t(c * size);
                out.push_back(component(p, a.componentType, where));
            }
        }
        return out;
    }

    double component(const unsigned char* p, int type, const std::string& where) const {
        switch (type) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                float v = 0;
                std::memcpy(&v, p, 4);
                return v;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
                uint32_t v = 0;
                std::memcpy(&v, p, 4);
                return v;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                uint16_t v = 0;
                std::memcpy(&v, p, 2);
                return v;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                return *p;
            default:
                fail(where + ": component type " + std::to_string(type) + " is not read");
        }
    }

    glm::dvec3 vec3(const tinygltf::Value& v, const std::string& field) const {
        if (!v.IsArray() || v.ArrayLen() != 3) {
            fail(field + ": must be an array of 3 numbers");
        }
        glm::dvec3 out;
        for (int i = 0; i < 3; ++i) {
            if (!v.Get(i).IsNumber()) {
                fail(field + ": must be an array of 3 numbers");
            }
            out[i] = v.Get(i).GetNumberAsDouble();
        }
        return out;
    }
};

glm::dmat4 localTransform(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        return glm::make_mat4(node.matrix.data());
    }
    glm::dmat4 m(1.0);
    if (node.translation.size() == 3) {
        m = glm::translate(m, glm::make_vec3(node.translation.data()));
    }
    if (node.rotation.size() == 4) {
        const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        m *= glm::mat4_cast(q);
    }
    if (node.scale.size() == 3) {
        m = glm::scale(m, glm::make_vec3(node.scale.data()));
    }
    return m;
}

void addMesh(const Reader& r, int meshIndex, const glm::dmat4& world, Scene& scene) {
    const tinygltf::Mesh& mesh = r.model.meshes.at(size_t(meshIndex));
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        const tinygltf::Primitive& prim = mesh.primitives[p];
        const std::string field =
            "meshes[" + std::to_string(meshIndex) + "].primitives[" + std::to_string(p) + "]";
        if (prim.mode != TINYGLTF_MODE_TRIANGLES) {
            r.fail(field + ".mode = " + std::to_string(prim.mode) + ": only triangles are drawn");
        }
        const auto position = prim.attributes.find("POSITION");
        const auto normal = prim.attributes.find("NORMAL");
        if (position == prim.attributes.end() || normal == prim.attributes.end()) {
            r.fail(field + ".attributes: POSITION and NORMAL are both needed");
        }
        const std::vector<double> pos = r.read(position->second, 3, field + ".POSITION");
        const std::vector<double> nrm = r.read(normal->second, 3, field + ".NORMAL");
        if (nrm.size() != pos.size()) {
            r.fail(field + ": NORMAL and POSITION counts differ");
        }
        glm::vec3 albedo(1.0f);
        if (prim.material >= 0) {
            const std::vector<double>& f =
                r.model.materials.at(size_t(prim.material)).pbrMetallicRoughness.baseColorFactor;
            albedo = glm::vec3(float(f[0]), float(f[1]), float(f[2]));
        }
        const size_t base = scene.vertices.size();
        const size_t count = pos.size() / 3;
        for (size_t i = 0; i < count; ++i) {
            const glm::dvec3 p3 =
                glm::dvec3(world * glm::dvec4(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], 1.0));
            const glm::dvec3 n3 = glm::normalize(
                normalMatrix * glm::dvec3(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]));
            scene.vertices.push_back({glm::vec3(p3), glm::vec3(n3), albedo});
            scene.boundsMin = base + i == 0 ? p3 : glm::min(scene.boundsMin, p3);
            scene.boundsMax = base + i == 0 ? p3 : glm::max(scene.boundsMax, p3);
        }
        std::vector<double> indices;
        if (prim.indices >= 0) {
            indices = r.read(prim.indices, 1, field + ".indices");
        } else {
            for (size_t i = 0; i < count; ++i) {
                indices.push_back(double(i));
            }
        }
        if (indices.size() % 3 != 0) {
            r.fail(field + ": " + std::to_string(indices.size()) + " indices are not triangles");
        }
        for (double index : indices) {
            if (index >= double(count)) {
                r.fail(field + ".indices: index " + std::to_string(size_t(index)) +
                       " >= " + std::to_string(count) + " vertices");
            }
            scene.indices.push_back(uint32_t(base + size_t(index)));
        }
    }
}

void readCamera(const Reader& r, int index, const glm::dmat4& world, Scene& scene) {
    const tinygltf::Camera& c = r.model.cameras.at(size_t(index));
    const std::string field = "cameras[" + std::to_string(index) + "]";
    if (c.type != "perspective") {
        r.fail(field + ".type = \"" + c.type + "\": the engine draws perspective cameras");
    }
    if (!(c.perspective.zfar > c.perspective.znear) || !(c.perspective.znear > 0.0)) {
        r.fail(field + ".perspective: needs 0 < znear < zfar (a finite zfar ends the medium)");
    }
    scene.camera = {world, c.perspective.yfov, c.perspective.znear, c.perspective.zfar};
}

void readLight(const Reader& r, const tinygltf::Value& reference, const glm::dmat4& world,
               Scene& scene) {
    const tinygltf::Value& index = reference.Get("light");
    if (!index.IsInt() || index.Get<int>() < 0 ||
        size_t(index.Get<int>()) >= r.model.lights.size()) {
        r.fail("a node's KHR_lights_punctual.light is not an index into the lights");
    }
    const tinygltf::Light& l = r.model.lights[size_t(index.Get<int>())];
    Light& light = scene.light;
    if (l.type == "point") {
        light.kind = LightKind::Point;
    } else if (l.type == "spot") {
        light.kind = LightKind::Spot;
        light.innerConeAngle = l.spot.innerConeAngle;
        light.outerConeAngle = l.spot.outerConeAngle;
    } else {
        r.fail("KHR_lights_punctual light type \"" + l.type +
               "\": the engine's shadow pass draws point and spot lights only");
    }
    const glm::dvec3 color = l.color.size() == 3 ? glm::make_vec3(l.color.data()) : glm::dvec3(1.0);
    light.intensity = l.intensity * color;
    light.position = glm::dvec3(world[3]);
    light.direction = glm::normalize(-glm::dvec3(world[2]));
    light.up = glm::normalize(glm::dvec3(world[1]));
}

void readMedium(const Reader& r, Scene& scene) {
    const auto found = r.model.extensions.find("VOLSHADOW_medium");
    if (found == r.model.extensions.end()) {
        return;
    }
    const tinygltf::Value& m = found->second;
    const std::string field = "extensions.VOLSHADOW_medium";
    if (!m.IsObject() || !m.Get("g").IsNumber()) {
        r.fail(field + ": needs sigmaS, sigmaA and g");
    }
    scene.medium =
        Medium{r.vec3(m.Get("sigmaS"), field + ".sigmaS"),
               r.vec3(m.Get("sigmaA"), field + ".sigmaA"), m.Get("g").GetNumberAsDouble()};
}

}  // namespace

Scene loadScene(const std::string& path) {
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string error;
    std::string warning;
    const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
    const bool ok = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                           : loader.LoadASCIIFromFile(&model, &error, &warning, path);
    if (!ok) {
        while (!error.empty() && std::isspace(static_cast<unsigned char>(error.back()))) {
            error.pop_back();
        }
        fail(path + ": cannot load: " + error);
    }
    const Reader r{model, path};
    Scene scene;
    scene.path = path;
    bool haveCamera = false;
    bool haveLight = false;
    const std::function<void(int, const glm::dmat4&)> visit = [&](int index,
                                                                  const glm::dmat4& parent) {
        const tinygltf::Node& node = model.nodes.at(size_t(index));
        const glm::dmat4 world = parent * localTransform(node);
        if (node.mesh >= 0) {
            addMesh(r, node.mesh, world, scene);
        }
        if (node.camera >= 0 && !haveCamera) {
            readCamera(r, node.camera, world, scene);
            haveCamera = true;
        }
        const auto light = node.extensions.find("KHR_lights_punctual");
        if (light != node.extensions.end() && !haveLight) {
            readLight(r, light->second, world, scene);
            haveLight = true;
        }
        for (int child : node.children) {
            visit(child, world);
        }
    };
    const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (size_t(sceneIndex) >= model.scenes.size()) {
        r.fail("no scene to draw");
    }
    for (int node : model.scenes[size_t(sceneIndex)].nodes) {
        visit(node, glm::dmat4(1.0));
    }
    if (!haveCamera || !haveLight) {
        r.fail(std::string("the scene has no ") +
               (haveCamera ? "KHR_lights_punctual light" : "camera"));
    }
    if (scene.indices.empty()) {
        r.fail("the scene has no triangles to cast shadows");
    }
    readMedium(r, scene);
    return scene;
}

}  // namespace host
