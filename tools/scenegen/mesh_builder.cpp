#include "mesh_builder.hpp"

#include <cmath>
#include <numbers>

namespace vs::scenegen {

double quantize(double x) {
    const double q = std::round(x * 1.0e6) / 1.0e6;
    return q == 0.0 ? 0.0 : q;  // no "-0.0" in the output
}

uint32_t MeshBuilder::addVertex(const glm::dvec3& p, const glm::dvec3& n, glm::dvec2 uv) {
    const glm::dvec3 unit = glm::normalize(n);
    positions_.emplace_back(quantize(p.x), quantize(p.y), quantize(p.z));
    normals_.emplace_back(quantize(unit.x), quantize(unit.y), quantize(unit.z));
    uvs_.emplace_back(quantize(uv.x), quantize(uv.y));
    return static_cast<uint32_t>(positions_.size() - 1);
}

void MeshBuilder::addQuad(const glm::dvec3& origin, const glm::dvec3& u, const glm::dvec3& v,
                          glm::dvec2 uvScale) {
    const glm::dvec3 n = glm::cross(u, v);
    // glTF uv (0,0) is the top-left texel: v grows against the quad's v edge.
    const uint32_t i0 = addVertex(origin, n, {0.0, uvScale.y});
    const uint32_t i1 = addVertex(origin + u, n, {uvScale.x, uvScale.y});
    const uint32_t i2 = addVertex(origin + u + v, n, {uvScale.x, 0.0});
    const uint32_t i3 = addVertex(origin + v, n, {0.0, 0.0});
    indices_.insert(indices_.end(), {i0, i1, i2, i0, i2, i3});
}

void MeshBuilder::addBoxFaces(const glm::dvec3& lo, const glm::dvec3& x, const glm::dvec3& y,
                              const glm::dvec3& z, Facing facing) {
    // Each face is listed with the edge pair whose cross product points outward; an inward
    // box swaps the pair.
    const bool out = facing == Facing::Outward;
    addQuad(lo, out ? z : y, out ? y : z);      // -x face
    addQuad(lo + x, out ? y : z, out ? z : y);  // +x face
    addQuad(lo, out ? x : z, out ? z : x);      // -y face
    addQuad(lo + y, out ? z : x, out ? x : z);  // +y face
    addQuad(lo, out ? y : x, out ? x : y);      // -z face
    addQuad(lo + z, out ? x : y, out ? y : x);  // +z face
}

void MeshBuilder::addBox(const glm::dvec3& min, const glm::dvec3& max, Facing facing) {
    const glm::dvec3 e = max - min;
    addBoxFaces(min, {e.x, 0.0, 0.0}, {0.0, e.y, 0.0}, {0.0, 0.0, e.z}, facing);
}

void MeshBuilder::addOrientedBox(const glm::dvec3& c, const glm::dvec3& a0, const glm::dvec3& a1,
                                 const glm::dvec3& a2, const glm::dvec3& h) {
    const glm::dvec3 x = a0 * (2.0 * h.x), y = a1 * (2.0 * h.y), z = a2 * (2.0 * h.z);
    addBoxFaces(c - 0.5 * (x + y + z), x, y, z, Facing::Outward);
}

void MeshBuilder::addCylinder(const glm::dvec3& baseCentre, double radius, double height,
                              int sides) {
    addPrism(baseCentre, std::vector<double>(static_cast<size_t>(sides), radius), height);
}

void MeshBuilder::addPrism(const glm::dvec3& baseCentre, const std::vector<double>& radii,
                           double height) {
    const int sides = static_cast<int>(radii.size());
    const glm::dvec3 top = baseCentre + glm::dvec3(0.0, height, 0.0);
    auto ring = [&](int i) {
        const double a = 2.0 * std::numbers::pi * i / sides;
        return glm::dvec3(std::cos(a), 0.0, -std::sin(a));  // counter-clockwise seen from +Y
    };
    auto rim = [&](int i) { return radii[static_cast<size_t>(i % sides)] * ring(i % sides); };
    // Sides: one vertex pair per outline point (the seam repeats the first for the uvs),
    // normals smoothed across the outline.
    const uint32_t first = static_cast<uint32_t>(positions_.size());
    for (int i = 0; i <= sides; ++i) {
        const glm::dvec3 tangent = rim(i + 1) - rim(i + sides - 1);
        const glm::dvec3 n = glm::cross(tangent, glm::dvec3(0.0, 1.0, 0.0));
        const double u = static_cast<double>(i) / sides;
        addVertex(baseCentre + rim(i), n, {u, 1.0});
        addVertex(top + rim(i), n, {u, 0.0});
    }
    for (int i = 0; i < sides; ++i) {
        const uint32_t b0 = first + 2 * i, t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
        indices_.insert(indices_.end(), {b0, b1, t1, b0, t1, t0});
    }
    // Caps: fans around a centre vertex.
    for (int cap = 0; cap < 2; ++cap) {
        const glm::dvec3 n{0.0, cap == 0 ? -1.0 : 1.0, 0.0};
        const glm::dvec3 centre = cap == 0 ? baseCentre : top;
        const uint32_t mid = addVertex(centre, n, {0.5, 0.5});
        const uint32_t rimStart = static_cast<uint32_t>(positions_.size());
        for (int i = 0; i < sides; ++i) {
            const glm::dvec3 d = ring(i);
            addVertex(centre + rim(i), n, {0.5 + 0.5 * d.x, 0.5 + 0.5 * d.z});
        }
        for (int i = 0; i < sides; ++i) {
            const uint32_t a = rimStart + i, b = rimStart + (i + 1) % sides;
            if (cap == 0) {
                indices_.insert(indices_.end(), {mid, b, a});
            } else {
                indices_.insert(indices_.end(), {mid, a, b});
            }
        }
    }
}

}  // namespace vs::scenegen
