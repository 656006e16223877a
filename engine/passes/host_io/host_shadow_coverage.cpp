#include "passes/host_io/host_shadow_coverage.hpp"

#include <cmath>
#include <vector>

namespace vs::passes {

namespace {

// A linear function c + ca a + cb b of the face coordinates (a, b).
struct Linear {
    double c = 0.0, ca = 0.0, cb = 0.0;
    double at(const glm::dvec2& p) const { return c + ca * p.x + cb * p.y; }
};

// Sutherland-Hodgman: the part of a convex polygon where f >= 0.
std::vector<glm::dvec2> clip(const std::vector<glm::dvec2>& polygon, const Linear& f) {
    std::vector<glm::dvec2> out;
    for (size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2& p = polygon[i];
        const glm::dvec2& q = polygon[(i + 1) % polygon.size()];
        const double fp = f.at(p);
        const double fq = f.at(q);
        if (fp >= 0.0) {
            out.push_back(p);
        }
        if ((fp >= 0.0) != (fq >= 0.0)) {
            out.push_back(p + (q - p) * (fp / (fp - fq)));
        }
    }
    return out;
}

}  // namespace

uint32_t hostLayersMeetingFace(const HostShadowParams& host, uint32_t layers,
                               const scene::CubeFaceAxes& face, const glm::dvec3& origin,
                               uint32_t size) {
    // Texel centres lie at least a texel's half width (1 / size in face coordinates) inside
    // the face's square; the square shrunk by half of that holds them all with room to spare,
    // and excludes the face's own edges, along which the neighbouring faces' frusta meet it.
    const double inset = 1.0 - 0.5 / double(size);
    const std::vector<glm::dvec2> square{
        {-inset, -inset}, {inset, -inset}, {inset, inset}, {-inset, inset}};
    uint32_t mask = 0;
    for (uint32_t k = 0; k < layers && k < 6; ++k) {
        // The ray of (a, b) is d = m + a s + b t, its point at unit distance origin + d / |d|,
        // in the layer's clip space c0 + (a cs + b ct + cm) / |d|. Inside: w +- x >= 0 and
        // w +- y >= 0, times |d| > 0: |d| k0 + L(a, b) >= 0 with L linear; |d| lies in
        // [1, sqrt 3] on a face, so L + sqrt(3) |k0| >= 0 holds wherever the exact test does.
        const glm::dmat4 vp(host.viewProjection[k]);
        const glm::dvec4 c0 = vp * glm::dvec4(origin, 1.0);
        const glm::dvec4 cs = vp * glm::dvec4(face.s, 0.0);
        const glm::dvec4 ct = vp * glm::dvec4(face.t, 0.0);
        const glm::dvec4 cm = vp * glm::dvec4(face.m, 0.0);
        std::vector<glm::dvec2> region = square;
        for (int axis = 0; axis < 2 && !region.empty(); ++axis) {
            for (double sign : {1.0, -1.0}) {
                const auto part = [&](const glm::dvec4& v) { return v.w + sign * v[axis]; };
                Linear f{part(cm), part(cs), part(ct)};
                // Measured in face coordinates, relaxed by the apex's offset and by float
                // rounding (the shader tests in float).
                const double norm = std::hypot(f.ca, f.cb);
                if (norm > 0.0) {
                    f = {f.c / norm, f.ca / norm, f.cb / norm};
                }
                f.c += std::sqrt(3.0) * std::abs(part(c0)) / std::max(norm, 1e-300) + 1e-5;
                region = clip(region, f);
                if (region.empty()) {
                    break;
                }
            }
        }
        if (!region.empty()) {
            mask |= 1u << k;
        }
    }
    return mask;
}

std::array<uint32_t, 6> hostLayersOfEachFace(const HostShadowParams& host, uint32_t layers,
                                             const glm::dvec3& origin, uint32_t size) {
    std::array<uint32_t, 6> out{};
    for (size_t f = 0; f < out.size(); ++f) {
        out[f] = hostLayersMeetingFace(host, layers, scene::kCubeFaces[f], origin, size);
    }
    return out;
}

}  // namespace vs::passes
