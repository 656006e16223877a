#pragma once
// A simple bounding volume hierarchy over the scene's triangles, in double precision, for the
// reference's exact camera-ray hits and exact light visibility. Built once, then read-only
// (safe to share between threads).

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vs::reference {

struct Triangle {
    glm::dvec3 p0, p1, p2;
};

class TriangleBvh {
public:
    explicit TriangleBvh(std::vector<Triangle> triangles);
    /// All triangles of `scene` (world space vertices, every draw range).
    static TriangleBvh fromScene(const scene::Scene& scene);

    size_t size() const { return triangles_.size(); }
    bool empty() const { return triangles_.empty(); }
    /// Box around every triangle (min > max when empty).
    glm::dvec3 boundsMin() const;
    glm::dvec3 boundsMax() const;
    const Triangle& triangle(size_t i) const { return triangles_[i]; }

    /// Nearest hit distance t in [tMin, tMax] along origin + t dir (two-sided triangles).
    std::optional<double> closestHit(const glm::dvec3& origin, const glm::dvec3& dir, double tMin,
                                     double tMax) const;
    /// Whether any triangle is hit with t in [tMin, tMax].
    bool anyHit(const glm::dvec3& origin, const glm::dvec3& dir, double tMin, double tMax) const;
    /// Every hit distance in [tMin, tMax], unsorted.
    std::vector<double> allHits(const glm::dvec3& origin, const glm::dvec3& dir, double tMin,
                                double tMax) const;

    /// Calls visit(triangleIndex) for every triangle in a leaf whose box, and every ancestor's
    /// box, passes boxTest(lo, hi). The test must be conservative.
    template <typename BoxTest, typename Visit>
    void query(BoxTest&& boxTest, Visit&& visit) const {
        if (nodes_.empty()) {
            return;
        }
        // Depth is capped when building (kMaxDepth), so a fixed stack suffices.
        uint32_t stack[kMaxDepth + 2];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const uint32_t index = stack[--top];
            const Node& node = nodes_[index];
            if (!boxTest(node.lo, node.hi)) {
                continue;
            }
            if (node.count > 0) {
                for (uint32_t i = 0; i < node.count; ++i) {
                    visit(static_cast<size_t>(order_[node.first + i]));
                }
            } else {
                stack[top++] = node.first;  // right child
                stack[top++] = index + 1;   // left child
            }
        }
    }

private:
    static constexpr int kMaxDepth = 60;

    struct Node {
        glm::dvec3 lo{0.0}, hi{0.0};
        uint32_t first = 0;  ///< leaf: first entry of order_; interior: right child index
        uint32_t count = 0;  ///< leaf: number of triangles; 0 for an interior node
    };

    uint32_t build(uint32_t begin, uint32_t end, std::vector<glm::dvec3>& centroids, int depth);
    template <typename OnHit>
    void traverse(const glm::dvec3& origin, const glm::dvec3& dir, double tMin, double& tMax,
                  OnHit&& onHit) const;

    std::vector<Triangle> triangles_;
    std::vector<uint32_t> order_;
    std::vector<Node> nodes_;
};

/// Moller-Trumbore ray/triangle intersection, two-sided; the hit distance or nothing.
std::optional<double> intersectTriangle(const Triangle& tri, const glm::dvec3& origin,
                                        const glm::dvec3& dir);

}  // namespace vs::reference
