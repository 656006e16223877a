#include "reference/triangle_bvh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.hpp"

namespace vs::reference {

namespace {

constexpr uint32_t kLeafSize = 4;

// Slab test; inv holds 1/dir (infinite for a zero component). fmin/fmax drop the NaN that
// 0 * inf gives for an origin exactly on a slab, which keeps the test conservative.
bool hitsBox(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dvec3& origin,
             const glm::dvec3& inv, double tMin, double tMax) {
    for (int a = 0; a < 3; ++a) {
        const double t1 = (lo[a] - origin[a]) * inv[a];
        const double t2 = (hi[a] - origin[a]) * inv[a];
        tMin = std::fmax(tMin, std::fmin(t1, t2));
        tMax = std::fmin(tMax, std::fmax(t1, t2));
    }
    return tMin <= tMax;
}

}  // namespace

std::optional<double> intersectTriangle(const Triangle& tri, const glm::dvec3& origin,
                                        const glm::dvec3& dir) {
    const glm::dvec3 e1 = tri.p1 - tri.p0;
    const glm::dvec3 e2 = tri.p2 - tri.p0;
    const glm::dvec3 p = glm::cross(dir, e2);
    const double det = glm::dot(e1, p);
    if (det == 0.0 || !std::isfinite(det)) {
        return std::nullopt;  // parallel (or degenerate): the line grazes at most an edge
    }
    const double inv = 1.0 / det;
    const glm::dvec3 s = origin - tri.p0;
    const double u = glm::dot(s, p) * inv;
    if (u < 0.0 || u > 1.0) {
        return std::nullopt;
    }
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(dir, q) * inv;
    if (v < 0.0 || u + v > 1.0) {
        return std::nullopt;
    }
    return glm::dot(e2, q) * inv;
}

TriangleBvh::TriangleBvh(std::vector<Triangle> triangles) : triangles_(std::move(triangles)) {
    if (triangles_.size() >= std::numeric_limits<uint32_t>::max() / 2) {
        fail("TriangleBvh: {} triangles is more than it indexes", triangles_.size());
    }
    if (triangles_.empty()) {
        return;
    }
    order_.resize(triangles_.size());
    std::iota(order_.begin(), order_.end(), 0u);
    std::vector<glm::dvec3> centroids(triangles_.size());
    for (size_t i = 0; i < triangles_.size(); ++i) {
        const Triangle& t = triangles_[i];
        centroids[i] = (t.p0 + t.p1 + t.p2) / 3.0;
    }
    nodes_.reserve(2 * triangles_.size() / kLeafSize + 2);
    build(0, static_cast<uint32_t>(triangles_.size()), centroids, 0);
}

TriangleBvh TriangleBvh::fromScene(const scene::Scene& scene) {
    if (scene.indices.size() % 3 != 0) {
        fail("{}: {} indices is not a triangle list", scene.source, scene.indices.size());
    }
    std::vector<Triangle> triangles;
    triangles.reserve(scene.indices.size() / 3);
    for (size_t i = 0; i < scene.indices.size(); i += 3) {
        const auto vertex = [&](size_t k) {
            const uint32_t index = scene.indices[i + k];
            if (index >= scene.vertices.size()) {
                fail("{}: index {} out of range ({} vertices)", scene.source, index,
                     scene.vertices.size());
            }
            return glm::dvec3(scene.vertices[index].position);
        };
        triangles.push_back({vertex(0), vertex(1), vertex(2)});
    }
    return TriangleBvh(std::move(triangles));
}

glm::dvec3 TriangleBvh::boundsMin() const {
    return nodes_.empty() ? glm::dvec3(std::numeric_limits<double>::infinity()) : nodes_[0].lo;
}

glm::dvec3 TriangleBvh::boundsMax() const {
    return nodes_.empty() ? glm::dvec3(-std::numeric_limits<double>::infinity()) : nodes_[0].hi;
}

uint32_t TriangleBvh::build(uint32_t begin, uint32_t end, std::vector<glm::dvec3>& centroids,
                            int depth) {
    const auto index = static_cast<uint32_t>(nodes_.size());
    nodes_.emplace_back();
    glm::dvec3 lo(std::numeric_limits<double>::infinity());
    glm::dvec3 hi(-std::numeric_limits<double>::infinity());
    glm::dvec3 clo = lo;
    glm::dvec3 chi = hi;
    for (uint32_t i = begin; i < end; ++i) {
        const Triangle& t = triangles_[order_[i]];
        lo = glm::min(lo, glm::min(t.p0, glm::min(t.p1, t.p2)));
        hi = glm::max(hi, glm::max(t.p0, glm::max(t.p1, t.p2)));
        clo = glm::min(clo, centroids[order_[i]]);
        chi = glm::max(chi, centroids[order_[i]]);
    }
    nodes_[index].lo = lo;
    nodes_[index].hi = hi;
    const glm::dvec3 extent = chi - clo;
    const int axis =
        extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    if (end - begin <= kLeafSize || depth >= kMaxDepth || !(extent[axis] > 0.0)) {
        nodes_[index].first = begin;
        nodes_[index].count = end - begin;
        return index;
    }
    // Median split along the longest centroid axis: balanced, so depth stays ~log2(n).
    const uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(
        order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
        [&](uint32_t a, uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
    build(begin, mid, centroids, depth + 1);  // left child lands at index + 1
    const uint32_t right = build(mid, end, centroids, depth + 1);
    nodes_[index].first = right;
    nodes_[index].count = 0;
    return index;
}

template <typename OnHit>
void TriangleBvh::traverse(const glm::dvec3& origin, const glm::dvec3& dir, double tMin,
                           double& tMax, OnHit&& onHit) const {
    if (nodes_.empty()) {
        return;
    }
    const glm::dvec3 inv(1.0 / dir.x, 1.0 / dir.y, 1.0 / dir.z);
    uint32_t stack[kMaxDepth + 2];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const uint32_t index = stack[--top];
        const Node& node = nodes_[index];
        if (!hitsBox(node.lo, node.hi, origin, inv, tMin, tMax)) {
            continue;
        }
        if (node.count > 0) {
            for (uint32_t i = 0; i < node.count; ++i) {
                const uint32_t tri = order_[node.first + i];
                const std::optional<double> t = intersectTriangle(triangles_[tri], origin, dir);
                if (t && *t >= tMin && *t <= tMax) {
                    if (!onHit(*t)) {
                        return;
                    }
                }
            }
        } else {
            stack[top++] = node.first;
            stack[top++] = index + 1;
        }
    }
}

std::optional<double> TriangleBvh::closestHit(const glm::dvec3& origin, const glm::dvec3& dir,
                                              double tMin, double tMax) const {
    std::optional<double> best;
    traverse(origin, dir, tMin, tMax, [&](double t) {
        best = t;
        tMax = t;  // shrinks the box tests of the rest of the traversal
        return true;
    });
    return best;
}

bool TriangleBvh::anyHit(const glm::dvec3& origin, const glm::dvec3& dir, double tMin,
                         double tMax) const {
    bool hit = false;
    traverse(origin, dir, tMin, tMax, [&](double) {
        hit = true;
        return false;
    });
    return hit;
}

std::vector<double> TriangleBvh::allHits(const glm::dvec3& origin, const glm::dvec3& dir,
                                         double tMin, double tMax) const {
    std::vector<double> hits;
    traverse(origin, dir, tMin, tMax, [&](double t) {
        hits.push_back(t);
        return true;
    });
    return hits;
}

}  // namespace vs::reference
