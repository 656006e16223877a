#include "reference/geometric_visibility.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "reference/lit_intervals.hpp"

namespace vs::reference {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The set of s where every recorded a + b s >= 0 holds: an interval (maybe empty).
struct LinearRange {
    double lo = -kInf;
    double hi = kInf;
    bool empty = false;

    void require(double a, double b) {
        if (b > 0.0) {
            lo = std::max(lo, -a / b);
        } else if (b < 0.0) {
            hi = std::min(hi, -a / b);
        } else if (a < 0.0) {
            empty = true;
        }
    }
};

struct Segment {
    glm::dvec3 a, b;
};

// The triangle's cut by the plane through q with unit normal n: none, one segment, or its
// three edges when it lies in the plane (its shadow inside the plane is then their union).
int clipTriangle(const Triangle& tri, const glm::dvec3& q, const glm::dvec3& n,
                 std::array<Segment, 3>& out) {
    const std::array<glm::dvec3, 3> p{tri.p0, tri.p1, tri.p2};
    std::array<double, 3> dist{};
    double extent = 0.0;
    for (int i = 0; i < 3; ++i) {
        dist[i] = glm::dot(p[i] - q, n);
        extent = std::max(extent, glm::length(p[i] - q));
    }
    const double tol = 1e-12 * extent;
    const auto onPlane = [&](int i) { return std::abs(dist[i]) <= tol; };
    if (onPlane(0) && onPlane(1) && onPlane(2)) {
        out = {Segment{p[0], p[1]}, Segment{p[1], p[2]}, Segment{p[2], p[0]}};
        return 3;
    }
    std::array<glm::dvec3, 4> points{};
    int count = 0;
    for (int i = 0; i < 3; ++i) {
        if (onPlane(i)) {
            points[count++] = p[i];
        }
    }
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        if (!onPlane(i) && !onPlane(j) && (dist[i] > 0.0) != (dist[j] > 0.0)) {
            points[count++] = p[i] + (p[j] - p[i]) * (dist[i] / (dist[i] - dist[j]));
        }
    }
    if (count < 2) {
        return 0;
    }
    // At most one crossing plus vertices on the plane; keep the two farthest apart.
    Segment best{points[0], points[1]};
    double bestLength = -1.0;
    for (int i = 0; i < count; ++i) {
        for (int j = i + 1; j < count; ++j) {
            const double l = glm::length(points[i] - points[j]);
            if (l > bestLength) {
                bestLength = l;
                best = {points[i], points[j]};
            }
        }
    }
    out[0] = best;
    return 1;
}

bool boxStraddlesPlane(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dvec3& q,
                       const glm::dvec3& n) {
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const glm::dvec3 half = 0.5 * (hi - lo);
    const double dist = glm::dot(centre - q, n);
    const double reach = glm::dot(half, glm::abs(n));
    return std::abs(dist) <= reach * (1.0 + 1e-9) + 1e-12 * glm::length(centre - q);
}

bool boxesOverlap(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dvec3& lo2,
                  const glm::dvec3& hi2) {
    return glm::all(glm::lessThanEqual(lo, hi2)) && glm::all(glm::lessThanEqual(lo2, hi));
}

}  // namespace

GeometricVisibility::GeometricVisibility(const scene::Light& light,
                                         std::shared_ptr<const TriangleBvh> bvh)
    : light_(light), bvh_(std::move(bvh)) {
    if (!bvh_) {
        fail("GeometricVisibility: no triangle BVH");
    }
    light_.direction = glm::normalize(light_.direction);
    if (!bvh_->empty()) {
        sceneScale_ = std::max(1e-300, glm::length(bvh_->boundsMax() - bvh_->boundsMin()));
    }
}

bool GeometricVisibility::lit(const glm::dvec3& point) const {
    if (light_.type == scene::LightType::Directional) {
        // Tiny offsets keep a point that lies on a surface from shadowing itself.
        return !bvh_->anyHit(point, -light_.direction, 1e-12 * sceneScale_, kInf);
    }
    const glm::dvec3 toLight = light_.position - point;
    const double len = glm::length(toLight);
    if (!(len > 0.0)) {
        return true;
    }
    return !bvh_->anyHit(point, toLight / len, 1e-12 * len, len * (1.0 - 1e-12));
}

std::vector<Interval> GeometricVisibility::lineShadows(const glm::dvec3& origin,
                                                       const glm::dvec3& dir,
                                                       double distance) const {
    // The light lies on the ray's line: a point is shadowed when a hit lies between it and
    // the light along the line. sLight is where the light is (+-infinity for a directional one,
    // behind the eye when the light travels along dir).
    double sLight = 0.0;
    if (light_.type == scene::LightType::Directional) {
        sLight = glm::dot(dir, light_.direction) > 0.0 ? -kInf : kInf;
    } else {
        sLight = glm::dot(light_.position - origin, dir);
    }
    std::vector<Interval> shadows;
    for (const double t : bvh_->allHits(origin, dir, -kInf, kInf)) {
        if (t > sLight) {
            shadows.push_back({t, kInf});
        } else if (t < sLight) {
            shadows.push_back({-kInf, t});
        }
    }
    return mergeIntervals(std::move(shadows), 0.0, distance);
}

std::vector<Interval> GeometricVisibility::shadowIntervals(const glm::dvec3& origin,
                                                           const glm::dvec3& dir,
                                                           double distance) const {
    std::vector<Interval> shadows;
    if (!(distance > 0.0) || bvh_->empty()) {
        return shadows;
    }
    const bool directional = light_.type == scene::LightType::Directional;
    const glm::dvec3 end = origin + distance * dir;
    const glm::dvec3 travel = light_.direction;
    // The plane through the ray and the light; q is a point on it.
    const glm::dvec3 q = directional ? origin : light_.position;
    const glm::dvec3 e = origin - light_.position;
    const glm::dvec3 normalRaw = directional ? glm::cross(dir, travel) : glm::cross(e, dir);
    const double reference = directional ? 1.0 : glm::length(e);
    if (!(glm::length(normalRaw) > 1e-12 * reference)) {
        return lineShadows(origin, dir, distance);
    }
    const glm::dvec3 n = glm::normalize(normalRaw);
    const auto cross2 = [&n](const glm::dvec3& a, const glm::dvec3& b) {
        return glm::dot(glm::cross(a, b), n);
    };

    // Only triangles that meet the planar region between the ray and the light can shadow
    // it: the triangle (light, origin, end), or for a directional light the strip from the
    // ray towards the light, cut where it leaves the scene's box.
    glm::dvec3 regionLo = glm::min(origin, end);
    glm::dvec3 regionHi = glm::max(origin, end);
    if (directional) {
        const glm::dvec3 lo = bvh_->boundsMin();
        const glm::dvec3 hi = bvh_->boundsMax();
        const double reach = glm::length(hi - lo) + glm::length(origin - 0.5 * (lo + hi)) +
                             glm::length(end - 0.5 * (lo + hi));
        regionLo = glm::min(regionLo, glm::min(origin, end) - travel * reach);
        regionHi = glm::max(regionHi, glm::max(origin, end) - travel * reach);
    } else {
        regionLo = glm::min(regionLo, light_.position);
        regionHi = glm::max(regionHi, light_.position);
    }

    const auto addSegment = [&](const Segment& seg) {
        LinearRange range;
        if (directional) {
            // P(s) = A + alpha (B - A) + lambda travel with alpha in [0, 1], lambda >= 0.
            const glm::dvec3 ab = seg.b - seg.a;
            const double area = cross2(travel, ab);
            if (!(std::abs(area) > 1e-14 * glm::length(ab))) {
                return;  // seen edge-on: its shadow has no area
            }
            const double sign = area > 0.0 ? 1.0 : -1.0;
            const glm::dvec3 oa = origin - seg.a;
            const glm::dvec3 ob = seg.b - origin;
            range.require(sign * cross2(travel, oa), sign * cross2(travel, dir));   // alpha >= 0
            range.require(sign * cross2(travel, ob), -sign * cross2(travel, dir));  // alpha <= 1
            range.require(-sign * cross2(ab, oa), -sign * cross2(ab, dir));         // lambda >= 0
        } else {
            // p(s) = e + s dir relative to the light must lie in the wedge spanned by a and b
            // and beyond the line through them.
            const glm::dvec3 a = seg.a - light_.position;
            const glm::dvec3 b = seg.b - light_.position;
            const double area = cross2(a, b);
            if (!(std::abs(area) > 1e-14 * glm::length(a) * glm::length(b))) {
                return;
            }
            const double sign = area > 0.0 ? 1.0 : -1.0;
            range.require(sign * cross2(a, e), sign * cross2(a, dir));
            range.require(sign * cross2(e, b), sign * cross2(dir, b));
            const glm::dvec3 ba = b - a;
            range.require(-sign * cross2(ba, e - a), -sign * cross2(ba, dir));
        }
        if (!range.empty && range.hi > range.lo) {
            shadows.push_back({range.lo, range.hi});
        }
    };

    bvh_->query(
        [&](const glm::dvec3& lo, const glm::dvec3& hi) {
            return boxesOverlap(lo, hi, regionLo, regionHi) && boxStraddlesPlane(lo, hi, q, n);
        },
        [&](size_t index) {
            std::array<Segment, 3> segments{};
            const int count = clipTriangle(bvh_->triangle(index), q, n, segments);
            for (int i = 0; i < count; ++i) {
                addSegment(segments[i]);
            }
        });
    for (Interval& i : shadows) {
        i.begin = std::max(i.begin, 0.0);
        i.end = std::min(i.end, distance);
    }
    std::erase_if(shadows, [](const Interval& i) { return !(i.end > i.begin); });
    return shadows;
}

std::optional<std::vector<Interval>> GeometricVisibility::litIntervals(const glm::dvec3& origin,
                                                                       const glm::dvec3& dir,
                                                                       double distance) const {
    if (!(distance > 0.0)) {
        return std::vector<Interval>{};
    }
    return complementIntervals(shadowIntervals(origin, dir, distance), 0.0, distance);
}

}  // namespace vs::reference
