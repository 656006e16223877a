#include "effect/effect_detection.hpp"

#include <algorithm>
#include <cmath>

namespace vs::effect {

namespace {

struct Plane {
    glm::dvec3 normal;  ///< outward: the hull lies where dot(normal, p) <= offset
    double offset;
};

// The faces of the convex hull of `points` (a handful): every plane through three of them
// with all the others on one side. Coplanar faces come out several times, which only repeats
// a test.
std::vector<Plane> hullFaces(const std::vector<glm::dvec3>& points) {
    double scale = 0.0;
    for (const glm::dvec3& p : points) {
        scale = std::max(scale, glm::length(p - points.front()));
    }
    const double slack = 1e-9 * std::max(scale, 1.0);
    std::vector<Plane> faces;
    const size_t n = points.size();
    for (size_t a = 0; a < n; ++a) {
        for (size_t b = a + 1; b < n; ++b) {
            for (size_t c = b + 1; c < n; ++c) {
                glm::dvec3 normal = glm::cross(points[b] - points[a], points[c] - points[a]);
                const double length = glm::length(normal);
                if (length <= 1e-12 * scale * scale) {
                    continue;  // three points on a line: no plane
                }
                normal /= length;
                double above = 0.0, below = 0.0;
                for (const glm::dvec3& p : points) {
                    const double side = glm::dot(normal, p - points[a]);
                    above = std::max(above, side);
                    below = std::min(below, side);
                }
                if (above > slack && below < -slack) {
                    continue;  // points on both sides: not a face
                }
                if (above > slack) {
                    normal = -normal;
                }
                faces.push_back({normal, glm::dot(normal, points[a]) + slack});
            }
        }
    }
    return faces;
}

bool outsideHull(const scene::Bounds& box, const std::vector<Plane>& faces) {
    for (const Plane& face : faces) {
        // The box's corner farthest into the hull along this face's inward normal.
        const glm::dvec3 inner(face.normal.x > 0.0 ? box.min.x : box.max.x,
                               face.normal.y > 0.0 ? box.min.y : box.max.y,
                               face.normal.z > 0.0 ? box.min.z : box.max.z);
        if (glm::dot(face.normal, inner) > face.offset) {
            return true;
        }
    }
    return false;
}

// Whether the sphere round `box` meets the spot light's cone (apex, unit axis, half angle).
bool meetsCone(const scene::Bounds& box, const scene::Light& light) {
    const glm::dvec3 centre = 0.5 * (box.min + box.max);
    const double radius = 0.5 * glm::length(box.max - box.min);
    const glm::dvec3 d = centre - light.position;
    const double along = glm::dot(d, light.direction);
    const double across = glm::length(d - along * light.direction);
    const double s = std::sin(light.outerConeAngle), c = std::cos(light.outerConeAngle);
    // Distance from the centre to the cone: to its side where the centre projects onto it,
    // to the apex behind it (the region of the apex's normal cone).
    const double distance = along * c + across * s >= 0.0 ? across * c - along * s : glm::length(d);
    return distance < radius;
}

// The camera's view pyramid: the eye and the four corners of the far plane.
std::vector<glm::dvec3> viewPyramid(const scene::Camera& camera, double aspect) {
    const glm::dvec3 right = glm::normalize(glm::cross(camera.forward, camera.up));
    const double halfHeight = std::tan(0.5 * camera.yfov) * camera.zfar;
    const double halfWidth = halfHeight * aspect;
    const glm::dvec3 centre = camera.position + camera.zfar * camera.forward;
    std::vector<glm::dvec3> points{camera.position};
    for (double x : {-1.0, 1.0}) {
        for (double y : {-1.0, 1.0}) {
            points.push_back(centre + x * halfWidth * right + y * halfHeight * camera.up);
        }
    }
    return points;
}

// The points whose hull holds every occluder that can block light reaching the view.
std::vector<glm::dvec3> occluderHullPoints(const scene::Scene& scene, double aspect) {
    std::vector<glm::dvec3> points = viewPyramid(scene.camera, aspect);
    if (scene.light.type != scene::LightType::Directional) {
        points.push_back(scene.light.position);
        return points;
    }
    // Swept towards the light far enough to pass all geometry.
    const glm::dvec3 towardsLight = -scene.light.direction;
    double nearest = glm::dot(points.front(), towardsLight);
    for (const glm::dvec3& p : points) {
        nearest = std::min(nearest, glm::dot(p, towardsLight));
    }
    double farthest = nearest;
    for (const glm::dvec3& p : scene::corners(scene.bounds)) {
        farthest = std::max(farthest, glm::dot(p, towardsLight));
    }
    const double sweep = farthest - nearest + 1.0;
    const size_t pyramid = points.size();
    for (size_t i = 0; i < pyramid; ++i) {
        points.push_back(points[i] + sweep * towardsLight);
    }
    return points;
}

}  // namespace

CasterBoxes::CasterBoxes(const scene::Scene& scene) {
    const size_t triangles = scene.indices.size() / 3;
    for (size_t first = 0; first < triangles; first += kTrianglesPerCasterBox) {
        scene::Bounds box;
        const size_t last = std::min(triangles, first + kTrianglesPerCasterBox);
        for (size_t i = first * 3; i < last * 3; ++i) {
            const glm::dvec3 p(scene.vertices[scene.indices[i]].position);
            box.min = box.empty ? p : glm::min(box.min, p);
            box.max = box.empty ? p : glm::max(box.max, p);
            box.empty = false;
        }
        boxes_.push_back(box);
    }
}

bool scatters(const scene::Medium& medium) {
    return std::max({medium.sigmaS.x, medium.sigmaS.y, medium.sigmaS.z}) > 0.0;
}

Effects detectEffects(const scene::Scene& scene, const CasterBoxes& casters, double aspect) {
    Effects effects;
    effects.scattering = scene.medium && scatters(*scene.medium);
    if (!scene.hasGeometry()) {
        return effects;
    }
    if (scene.light.type == scene::LightType::Spot && scene.light.texture) {
        effects.shadows = true;
        return effects;
    }
    const std::vector<Plane> faces = hullFaces(occluderHullPoints(scene, aspect));
    const bool spot = scene.light.type == scene::LightType::Spot;
    effects.shadows =
        std::any_of(casters.boxes().begin(), casters.boxes().end(), [&](const scene::Bounds& box) {
            return !outsideHull(box, faces) && (!spot || meetsCone(box, scene.light));
        });
    return effects;
}

}  // namespace vs::effect
