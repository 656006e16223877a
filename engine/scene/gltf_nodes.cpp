// The node hierarchy: checks that it is a forest (every index in range, at most one parent,
// no cycles), walks the default scene depth-first in document order without recursion (a
// hostile file can nest nodes arbitrarily deep) and composes world transforms in double
// precision.

#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "scene/gltf_context.hpp"

namespace vs::scene::gltf {

namespace {

bool finiteMatrix(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) {
                return false;
            }
        }
    }
    return true;
}

/// A node's transform property, read from our parse of the JSON: tinygltf 2.7 drops
/// translation/rotation/scale when a matrix is present, and an array whose first element is
/// not a number as if it were absent; both must be refused, not guessed at.
std::vector<double> transformNumbers(const Context& ctx, const Json& node, int index,
                                     std::string_view property, std::size_t expected) {
    const Json* value = member(node, property);
    if (!value) {
        return {};
    }
    const std::string field = fmt::format("nodes[{}].{}", index, property);
    if (!value->is_array() || value->size() != expected) {
        ctx.fail("{}: must be an array of {} numbers", field, expected);
    }
    std::vector<double> out(expected);
    for (std::size_t i = 0; i < expected; ++i) {
        out[i] = number(ctx, (*value)[i], fmt::format("{}[{}]", field, i));
    }
    return out;
}

glm::dmat4 localTransform(const Context& ctx, int index) {
    const Json* nodes = member(ctx.json, "nodes");
    const Json& node = (*nodes)[static_cast<std::size_t>(index)];  // tinygltf parsed the same
    const auto matrix = transformNumbers(ctx, node, index, "matrix", 16);
    const auto translation = transformNumbers(ctx, node, index, "translation", 3);
    const auto rotation = transformNumbers(ctx, node, index, "rotation", 4);
    const auto scale = transformNumbers(ctx, node, index, "scale", 3);

    if (!matrix.empty()) {
        if (!translation.empty() || !rotation.empty() || !scale.empty()) {
            ctx.fail("nodes[{}]: has both matrix and translation/rotation/scale", index);
        }
        const glm::dmat4 m = glm::make_mat4(matrix.data());  // glTF is column-major too
        if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0) {
            ctx.fail("nodes[{}].matrix: not an affine transform (its last row must be 0 0 0 1)",
                     index);
        }
        return m;
    }

    glm::dmat4 m(1.0);
    if (!translation.empty()) {
        m[3] = glm::dvec4(translation[0], translation[1], translation[2], 1.0);
    }
    if (!rotation.empty()) {
        // glTF stores x, y, z, w; glm::dquat's constructor takes w first.
        const glm::dquat q(rotation[3], rotation[0], rotation[1], rotation[2]);
        const double length = glm::length(q);
        if (!(length > 0.0) || !std::isfinite(length)) {
            ctx.fail("nodes[{}].rotation: zero-length quaternion", index);
        }
        // Exporters write unit quaternions rounded to float; normalise the rounding away.
        m = m * glm::dmat4(glm::mat3_cast(q / length));
    }
    if (!scale.empty()) {
        m = m * glm::dmat4(glm::dmat3(glm::dvec3(scale[0], 0, 0), glm::dvec3(0, scale[1], 0),
                                      glm::dvec3(0, 0, scale[2])));
    }
    return m;
}

/// Parent of every node (-1 for none), refusing out-of-range children and second parents.
std::vector<int> parentsOf(const Context& ctx) {
    const auto& nodes = ctx.model.nodes;
    std::vector<int> parent(nodes.size(), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const auto& children = nodes[i].children;
        for (std::size_t k = 0; k < children.size(); ++k) {
            const int child = children[k];
            if (child < 0 || static_cast<std::size_t>(child) >= nodes.size()) {
                ctx.fail("nodes[{}].children[{}] = {}: node index out of range ({} nodes)", i, k,
                         child, nodes.size());
            }
            if (static_cast<std::size_t>(child) == i) {
                ctx.fail("nodes[{}].children[{}]: the node is its own child (a cycle)", i, k);
            }
            const int other = parent[static_cast<std::size_t>(child)];
            if (other >= 0) {
                ctx.fail(
                    "nodes[{}].children[{}]: nodes[{}] is already a child of nodes[{}]; "
                    "a node reachable twice (two parents) is not allowed",
                    i, k, child, other);
            }
            parent[static_cast<std::size_t>(child)] = static_cast<int>(i);
        }
    }
    return parent;
}

/// With at most one parent each, a node that no parentless node reaches sits on or below a
/// cycle.
void refuseCycles(const Context& ctx, const std::vector<int>& parent) {
    const auto& nodes = ctx.model.nodes;
    std::vector<char> reached(nodes.size(), 0);
    std::vector<int> stack;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (parent[i] < 0) {
            stack.push_back(static_cast<int>(i));
        }
    }
    while (!stack.empty()) {
        const auto n = static_cast<std::size_t>(stack.back());
        stack.pop_back();
        reached[n] = 1;
        for (int child : nodes[n].children) {
            stack.push_back(child);
        }
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (!reached[i]) {
            // Walk up to a node on the cycle itself, to name it.
            std::size_t n = i;
            for (std::size_t step = 0; step < nodes.size(); ++step) {
                n = static_cast<std::size_t>(parent[n]);
            }
            ctx.fail("nodes[{}].children: a cycle in children (nodes[{}] is its own ancestor)",
                     parent[n], n);
        }
    }
}

}  // namespace

std::optional<NodeFrame> nodeFrame(const glm::dmat4& world) {
    const glm::dmat3 m(world);
    NodeFrame frame;
    frame.position = glm::dvec3(world[3]);
    const glm::dvec3 forward = m * glm::dvec3(0.0, 0.0, -1.0);
    const glm::dvec3 up = m * glm::dvec3(0.0, 1.0, 0.0);
    const double forwardLength = glm::length(forward);
    if (!(forwardLength > 0.0) || !std::isfinite(forwardLength)) {
        return std::nullopt;
    }
    frame.forward = forward / forwardLength;
    // Shear can tilt +Y off -Z; keep +Y as close as possible while orthogonal.
    const glm::dvec3 orthogonalUp = up - glm::dot(up, frame.forward) * frame.forward;
    const double upLength = glm::length(orthogonalUp);
    if (!(upLength > 1e-12 * glm::length(up)) || !std::isfinite(upLength)) {
        return std::nullopt;
    }
    frame.up = orthogonalUp / upLength;
    return frame;
}

int defaultSceneIndex(const Context& ctx) {
    const int count = static_cast<int>(ctx.model.scenes.size());
    if (count == 0) {
        ctx.fail("scenes: the file has no scene (volshadow needs one with a camera and a light)");
    }
    const int scene = ctx.model.defaultScene < 0 ? 0 : ctx.model.defaultScene;
    if (const Json* sceneValue = member(ctx.json, "scene")) {
        const uint64_t requested = index(ctx, *sceneValue, "scene");
        if (requested >= static_cast<uint64_t>(count)) {
            ctx.fail("scene = {}: out of range ({} scenes)", requested, count);
        }
    }
    return scene;
}

std::vector<NodeInstance> traverseDefaultScene(const Context& ctx) {
    const std::vector<int> parent = parentsOf(ctx);
    refuseCycles(ctx, parent);

    const int sceneIndex = defaultSceneIndex(ctx);
    const auto& roots = ctx.model.scenes[static_cast<std::size_t>(sceneIndex)].nodes;
    const auto& nodes = ctx.model.nodes;
    std::vector<char> isRoot(nodes.size(), 0);
    for (std::size_t k = 0; k < roots.size(); ++k) {
        const int root = roots[k];
        if (root < 0 || static_cast<std::size_t>(root) >= nodes.size()) {
            ctx.fail("scenes[{}].nodes[{}] = {}: node index out of range ({} nodes)", sceneIndex, k,
                     root, nodes.size());
        }
        const auto r = static_cast<std::size_t>(root);
        if (parent[r] >= 0) {
            ctx.fail(
                "scenes[{}].nodes[{}]: nodes[{}] is a child of nodes[{}], so it would be "
                "reachable twice",
                sceneIndex, k, root, parent[r]);
        }
        if (isRoot[r]) {
            ctx.fail(
                "scenes[{}].nodes[{}]: nodes[{}] is listed twice, so it would be reachable "
                "twice",
                sceneIndex, k, root);
        }
        isRoot[r] = 1;
    }

    std::vector<NodeInstance> out;
    std::vector<NodeInstance> stack;  // world holds the parent's transform until popped
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) {
        stack.push_back(NodeInstance{*it, glm::dmat4(1.0)});
    }
    while (!stack.empty()) {
        NodeInstance item = stack.back();
        stack.pop_back();
        item.world = item.world * localTransform(ctx, item.node);
        if (!finiteMatrix(item.world)) {
            ctx.fail(
                "nodes[{}]: its world transform is not finite (the hierarchy's transforms "
                "overflow)",
                item.node);
        }
        out.push_back(item);
        const auto& children = nodes[static_cast<std::size_t>(item.node)].children;
        for (auto it = children.rbegin(); it != children.rend(); ++it) {
            stack.push_back(NodeInstance{*it, item.world});
        }
    }
    return out;
}

}  // namespace vs::scene::gltf
