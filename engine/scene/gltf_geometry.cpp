// Mesh instances flattened into world space. Every primitive must be a triangle list; its
// triangles and vertices are counted against the caps before anything is read. Normals go
// through the inverse transpose; a mirroring transform (negative determinant) reverses the
// winding, as glTF requires, so that front faces stay front faces. Missing normals become flat
// (per-face) normals, as the glTF specification asks, which unshares the vertices. Skins and
// morph targets are ignored: the base mesh is drawn in its node's pose.

#include <cmath>
#include <utility>

#include <glm/gtc/matrix_inverse.hpp>

#include "scene/gltf_context.hpp"

namespace vs::scene::gltf {

namespace {

constexpr int kModeTriangles = TINYGLTF_MODE_TRIANGLES;

const char* modeName(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS:
            return "POINTS";
        case TINYGLTF_MODE_LINE:
            return "LINES";
        case TINYGLTF_MODE_LINE_LOOP:
            return "LINE_LOOP";
        case 3:
            return "LINE_STRIP";
        case TINYGLTF_MODE_TRIANGLE_STRIP:
            return "TRIANGLE_STRIP";
        case TINYGLTF_MODE_TRIANGLE_FAN:
            return "TRIANGLE_FAN";
        default:
            return "unknown";
    }
}

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

int attribute(const tinygltf::Primitive& primitive, const char* name) {
    const auto it = primitive.attributes.find(name);
    return it == primitive.attributes.end() ? -1 : it->second;
}

struct Totals {
    uint64_t triangles = 0;
    uint64_t vertices = 0;
};

class Flattener {
public:
    Flattener(const Context& ctx, Scene& scene) : ctx_(ctx), scene_(scene) {}

    void instance(const NodeInstance& instance, int meshIndex) {
        if (meshIndex < 0 || static_cast<std::size_t>(meshIndex) >= ctx_.model.meshes.size()) {
            ctx_.fail("nodes[{}].mesh = {}: out of range ({} meshes)", instance.node, meshIndex,
                      ctx_.model.meshes.size());
        }
        const auto& primitives = ctx_.model.meshes[static_cast<std::size_t>(meshIndex)].primitives;
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            primitive(instance, primitives[p],
                      fmt::format("meshes[{}].primitives[{}]", meshIndex, p));
        }
    }

private:
    void primitive(const NodeInstance& instance, const tinygltf::Primitive& prim,
                   const std::string& field) {
        const int mode = prim.mode < 0 ? kModeTriangles : prim.mode;
        if (mode != kModeTriangles) {
            ctx_.fail("{}.mode = {} ({}): not supported; only TRIANGLES (4)", field, mode,
                      modeName(mode));
        }
        const int positionAccessor = attribute(prim, "POSITION");
        if (positionAccessor < 0) {
            ctx_.fail("{}.attributes.POSITION: missing", field);
        }
        const int normalAccessor = attribute(prim, "NORMAL");
        const int uvAccessor = attribute(prim, "TEXCOORD_0");

        const uint32_t material = materialOf(prim, field, uvAccessor >= 0);

        // Caps first, from counts alone, so that a huge claimed count allocates nothing.
        const uint64_t positionCount =
            accessorCount(ctx_, positionAccessor, AccessorUse::Position, field + ".attributes");
        const uint64_t indexCount =
            prim.indices >= 0
                ? accessorCount(ctx_, prim.indices, AccessorUse::Indices, field + ".indices")
                : positionCount;
        if (indexCount % 3 != 0) {
            ctx_.fail("{}: {} {} is not a whole number of triangles", field, indexCount,
                      prim.indices >= 0 ? "indices" : "vertices");
        }
        const uint64_t triangles = indexCount / 3;
        const uint64_t vertices = normalAccessor >= 0 ? positionCount : indexCount;
        if (triangles > ctx_.limits.maxTriangles - totals_.triangles) {
            ctx_.fail(
                "{} (instanced by nodes[{}]): the scene would exceed {} triangles "
                "(LoadLimits::maxTriangles)",
                field, instance.node, ctx_.limits.maxTriangles);
        }
        if (vertices > ctx_.limits.maxVertices - totals_.vertices) {
            ctx_.fail(
                "{} (instanced by nodes[{}]): the scene would exceed {} vertices "
                "(LoadLimits::maxVertices)",
                field, instance.node, ctx_.limits.maxVertices);
        }
        totals_.triangles += triangles;
        totals_.vertices += vertices;

        const auto positions =
            readVec3(ctx_, positionAccessor, AccessorUse::Position, field + ".attributes");
        std::vector<glm::dvec3> normals;
        if (normalAccessor >= 0) {
            normals = readVec3(ctx_, normalAccessor, AccessorUse::Normal, field + ".attributes");
            sameCount(normals.size(), positions.size(), field, "NORMAL");
        }
        std::vector<glm::dvec2> uvs;
        if (uvAccessor >= 0) {
            uvs = readTexcoords(ctx_, uvAccessor, field + ".attributes");
            sameCount(uvs.size(), positions.size(), field, "TEXCOORD_0");
        }
        std::vector<uint32_t> indices;
        if (prim.indices >= 0) {
            indices = readIndices(ctx_, prim.indices, field + ".indices");
            for (std::size_t i = 0; i < indices.size(); ++i) {
                if (indices[i] >= positions.size()) {
                    ctx_.fail(
                        "accessors[{}] (indices of {}): element {} = {} is out of range of "
                        "the {} vertices",
                        prim.indices, field, i, indices[i], positions.size());
                }
            }
        } else {
            indices.resize(positions.size());
            for (std::size_t i = 0; i < indices.size(); ++i) {
                indices[i] = static_cast<uint32_t>(i);
            }
        }

        const glm::dmat3 linear(instance.world);
        const double det = glm::determinant(linear);
        if (det < 0.0) {
            for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
                std::swap(indices[t + 1], indices[t + 2]);
            }
        }
        // A singular transform (zero scale) flattens the instance; its triangles have no area
        // and no meaningful normal, so any unit vector will do.
        const bool singular = !(std::abs(det) > 0.0);
        const glm::dmat3 normalMatrix = singular ? glm::dmat3(1.0) : glm::inverseTranspose(linear);

        auto world = [&](std::size_t v) {
            const glm::dvec3 p = glm::dvec3(instance.world * glm::dvec4(positions[v], 1.0));
            if (!finite(p)) {
                ctx_.fail(
                    "nodes[{}]: a vertex of {} is not finite in world space (transform "
                    "overflow)",
                    instance.node, field);
            }
            return p;
        };
        auto uvOf = [&](std::size_t v) {
            return uvs.empty() ? glm::vec2(0.0f) : glm::vec2(uvs[v]);
        };

        DrawRange draw;
        draw.firstIndex = static_cast<uint32_t>(scene_.indices.size());
        draw.indexCount = static_cast<uint32_t>(indices.size());
        draw.material = material;
        const auto base = static_cast<uint32_t>(scene_.vertices.size());
        if (!normals.empty()) {
            for (std::size_t v = 0; v < positions.size(); ++v) {
                glm::dvec3 n = singular ? glm::dvec3(0, 1, 0) : normalMatrix * normals[v];
                const double length = glm::length(n);
                n = length > 0.0 && std::isfinite(length) ? n / length : glm::dvec3(0, 1, 0);
                emit(world(v), n, uvOf(v));
            }
            for (uint32_t i : indices) {
                scene_.indices.push_back(base + i);
            }
        } else {
            for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
                const glm::dvec3 a = world(indices[t]);
                const glm::dvec3 b = world(indices[t + 1]);
                const glm::dvec3 c = world(indices[t + 2]);
                glm::dvec3 n = glm::cross(b - a, c - a);
                const double length = glm::length(n);
                n = length > 0.0 && std::isfinite(length) ? n / length : glm::dvec3(0, 1, 0);
                for (std::size_t k = 0; k < 3; ++k) {
                    scene_.indices.push_back(static_cast<uint32_t>(scene_.vertices.size()));
                    emit(k == 0 ? a : k == 1 ? b : c, n, uvOf(indices[t + k]));
                }
            }
        }
        scene_.draws.push_back(draw);
    }

    void emit(const glm::dvec3& position, const glm::dvec3& normal, const glm::vec2& uv) {
        scene_.vertices.push_back(Vertex{glm::vec3(position), glm::vec3(normal), uv});
        Bounds& b = scene_.bounds;
        if (b.empty) {
            b.min = b.max = position;
            b.empty = false;
        } else {
            b.min = glm::min(b.min, position);
            b.max = glm::max(b.max, position);
        }
    }

    void sameCount(std::size_t count, std::size_t positions, const std::string& field,
                   const char* name) const {
        if (count != positions) {
            ctx_.fail("{}.attributes.{}: {} elements, but POSITION has {}", field, name, count,
                      positions);
        }
    }

    uint32_t materialOf(const tinygltf::Primitive& prim, const std::string& field, bool hasUv) {
        if (prim.material < 0) {
            if (!defaultMaterial_) {
                defaultMaterial_ = static_cast<uint32_t>(scene_.materials.size());
                scene_.materials.push_back(Material{});  // white, untextured
            }
            return *defaultMaterial_;
        }
        if (static_cast<std::size_t>(prim.material) >= ctx_.model.materials.size()) {
            ctx_.fail("{}.material = {}: out of range ({} materials)", field, prim.material,
                      ctx_.model.materials.size());
        }
        // extractMaterials ran first and kept glTF's order.
        const auto index = static_cast<uint32_t>(prim.material);
        if (scene_.materials[index].baseColorTexture && !hasUv) {
            ctx_.fail(
                "{}: materials[{}] has a baseColorTexture, but the primitive has no "
                "TEXCOORD_0",
                field, index);
        }
        return index;
    }

    const Context& ctx_;
    Scene& scene_;
    Totals totals_;
    std::optional<uint32_t> defaultMaterial_;
};

}  // namespace

void extractGeometry(const Context& ctx, const std::vector<NodeInstance>& instances, Scene& scene) {
    Flattener flattener(ctx, scene);
    for (const NodeInstance& instance : instances) {
        const int mesh = ctx.model.nodes[static_cast<std::size_t>(instance.node)].mesh;
        if (mesh >= 0) {
            flattener.instance(instance, mesh);
        }
    }
}

}  // namespace vs::scene::gltf
