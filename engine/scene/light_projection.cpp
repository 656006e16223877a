#include "scene/light_projection.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vs::scene {

namespace {

// A clip matrix from its rows, applied to (p - origin).
glm::mat4 clipFromRows(const glm::dvec4& x, const glm::dvec4& y, const glm::dvec4& z,
                       const glm::dvec4& w, const glm::dvec3& origin) {
    glm::dmat4 rows(1.0);
    const std::array<glm::dvec4, 4> r{x, y, z, w};
    for (int row = 0; row < 4; ++row) {
        for (int col = 0; col < 4; ++col) {
            rows[col][row] = r[row][col];
        }
    }
    glm::dmat4 translate(1.0);
    translate[3] = glm::dvec4(-origin, 1.0);
    return glm::mat4(rows * translate);
}

// Perspective rows: x_clip = s.d, y_clip = t.d, w_clip = m.d, depth 0 at near, 1 at far.
glm::mat4 perspective(const glm::dvec3& s, const glm::dvec3& t, const glm::dvec3& m, double near,
                      double far, const glm::dvec3& origin) {
    const double a = far / (far - near);
    const double b = -far * near / (far - near);
    return clipFromRows(glm::dvec4(s, 0), glm::dvec4(t, 0), glm::dvec4(a * m, b), glm::dvec4(m, 0),
                        origin);
}

double farthestCorner(const Bounds& bounds, const glm::dvec3& from) {
    double best = 0.0;
    for (const glm::dvec3& corner : corners(bounds)) {
        best = std::max(best, glm::length(corner - from));
    }
    return best;
}

}  // namespace

LightProjection makeLightProjection(const Scene& scene) {
    const Light& light = scene.light;
    LightProjection p;
    p.type = light.type;
    p.forward = glm::normalize(light.direction);
    // Keep `up` orthogonal to forward even when the node's +Y is not quite.
    glm::dvec3 up = light.up - glm::dot(light.up, p.forward) * p.forward;
    if (glm::length(up) < 1e-6) {
        up = std::abs(p.forward.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
        up -= glm::dot(up, p.forward) * p.forward;
    }
    p.up = glm::normalize(up);
    p.right = glm::cross(p.forward, p.up);

    const Bounds& bounds = scene.bounds;
    if (light.type == LightType::Directional) {
        const Sphere sphere = boundingSphere(bounds);
        const glm::dvec3 centre = sphere.centre;
        const double radius = sphere.radius * 1.01;
        p.radius = radius;
        p.origin = centre - radius * p.forward;
        p.depthRange = 2.0 * radius;
        p.faces = 1;
        const double inv = 1.0 / radius;
        p.viewProjection[0] =
            clipFromRows(glm::dvec4(p.right * inv, 0), glm::dvec4(-p.up * inv, 0),
                         glm::dvec4(p.forward / p.depthRange, 0), glm::dvec4(0, 0, 0, 1), p.origin);
        return p;
    }

    p.origin = light.position;
    p.depthRange = bounds.empty ? 1.0 : std::max(1e-6, farthestCorner(bounds, p.origin) * 1.01);
    p.nearPlane = p.depthRange * 1e-5;
    if (light.type == LightType::Spot) {
        if (light.outerConeAngle > kMaxSpotMapHalfAngle) {
            fail(
                "{}: spot light outer cone angle {} rad is wider than the {} rad a spot "
                "shadow map covers",
                scene.source, light.outerConeAngle, kMaxSpotMapHalfAngle);
        }
        p.tanHalf = std::tan(light.outerConeAngle);
        p.faces = 1;
        p.viewProjection[0] = perspective(p.right / p.tanHalf, -p.up / p.tanHalf, p.forward,
                                          p.nearPlane, p.depthRange, p.origin);
        return p;
    }
    p.faces = 6;
    for (uint32_t f = 0; f < 6; ++f) {
        p.viewProjection[f] = perspective(kCubeFaces[f].s, kCubeFaces[f].t, kCubeFaces[f].m,
                                          p.nearPlane, p.depthRange, p.origin);
    }
    return p;
}

ShadowLookup projectToShadowMap(const LightProjection& p, uint32_t size, const glm::dvec3& point) {
    ShadowLookup out;
    const double n = static_cast<double>(size);
    if (p.type == LightType::Directional) {
        const glm::dvec3 centre = p.origin + p.radius * p.forward;
        const glm::dvec3 rel = point - centre;
        const double u = 0.5 + 0.5 * glm::dot(rel, p.right) / p.radius;
        const double v = 0.5 - 0.5 * glm::dot(rel, p.up) / p.radius;
        out.valid = true;
        out.texel = {u * n, v * n};
        out.distance = glm::dot(point - p.origin, p.forward);
        return out;
    }
    const glm::dvec3 d = point - p.origin;
    out.distance = glm::length(d);
    if (p.type == LightType::Spot) {
        const double z = glm::dot(d, p.forward);
        if (z <= 0.0) {
            return out;
        }
        const double x = glm::dot(d, p.right) / (z * p.tanHalf);
        const double y = glm::dot(d, p.up) / (z * p.tanHalf);
        out.valid = std::abs(x) <= 1.0 && std::abs(y) <= 1.0;
        out.texel = {(0.5 + 0.5 * x) * n, (0.5 - 0.5 * y) * n};
        return out;
    }
    uint32_t face = 0;
    const glm::dvec3 a = glm::abs(d);
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x >= 0 ? 0 : 1;
    } else if (a.y >= a.z) {
        face = d.y >= 0 ? 2 : 3;
    } else {
        face = d.z >= 0 ? 4 : 5;
    }
    const CubeFaceAxes& f = kCubeFaces[face];
    const double ma = glm::dot(d, f.m);
    if (ma <= 0.0) {
        return out;  // the light's own position
    }
    out.valid = true;
    out.face = face;
    out.texel = {0.5 * (glm::dot(d, f.s) / ma + 1.0) * n, 0.5 * (glm::dot(d, f.t) / ma + 1.0) * n};
    return out;
}

bool litByShadowMap(const LightProjection& p, uint32_t size, std::span<const float> texels,
                    const glm::dvec3& point) {
    if (texels.size() != static_cast<size_t>(p.faces) * size * size) {
        fail("litByShadowMap: {} texels for a {}-face map of {}x{}", texels.size(), p.faces, size,
             size);
    }
    const ShadowLookup lookup = projectToShadowMap(p, size, point);
    if (!lookup.valid) {
        // Outside a spot cone no light arrives. Directional lookups are always valid, and a
        // point light's own position is lit by definition.
        return p.type == LightType::Point;
    }
    if (p.type == LightType::Directional && (lookup.texel.x < 0 || lookup.texel.y < 0 ||
                                             lookup.texel.x >= size || lookup.texel.y >= size)) {
        return true;  // the map covers all geometry; beyond it nothing can occlude
    }
    const auto clampIndex = [size](double t) {
        return static_cast<uint32_t>(std::clamp(std::floor(t), 0.0, double(size - 1)));
    };
    const size_t index =
        (static_cast<size_t>(lookup.face) * size + clampIndex(lookup.texel.y)) * size +
        clampIndex(lookup.texel.x);
    const double stored = texels[index];
    return lookup.distance <=
           stored * (1.0 + kShadowRelativeBias) + kShadowAbsoluteBias * p.depthRange;
}

}  // namespace vs::scene
