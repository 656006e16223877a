#include "minmax/epipolar_setup.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "reference/camera_rays.hpp"

namespace vs::minmax {

namespace {

struct CameraBasis {
    glm::dvec3 forward, up, right;
    double tanX = 1.0, tanY = 1.0;  ///< tan of the half angles
    double ndcX = 1.0, ndcY = 1.0;  ///< ndc of the outermost pixel centres: 1 - 1/W, 1 - 1/H
};

CameraBasis cameraBasis(const scene::Camera& camera, uint32_t width, uint32_t height) {
    CameraBasis b;
    b.forward = camera.forward;
    b.up = camera.up;
    b.right = glm::cross(camera.forward, camera.up);
    b.tanY = std::tan(0.5 * camera.yfov);
    b.tanX = b.tanY * static_cast<double>(width) / static_cast<double>(height);
    b.ndcX = 1.0 - 1.0 / static_cast<double>(width);
    b.ndcY = 1.0 - 1.0 / static_cast<double>(height);
    return b;
}

// The ray through ndc (x, y), as camera_rays.cpp builds it.
glm::dvec3 rayAtNdc(const CameraBasis& b, double x, double y) {
    return glm::normalize(b.forward + x * b.tanX * b.right + y * b.tanY * b.up);
}

// Whether `dir` lies inside the cone of pixel-centre rays (the rectangle of pixel centres).
bool insidePixelCentres(const CameraBasis& b, const glm::dvec3& dir) {
    const double z = glm::dot(dir, b.forward);
    if (!(z > 0.0)) {
        return false;
    }
    const double x = glm::dot(dir, b.right) / (z * b.tanX);
    const double y = glm::dot(dir, b.up) / (z * b.tanY);
    return std::abs(x) <= b.ndcX && std::abs(y) <= b.ndcY;
}

// Smallest angle between unit `p` and the points of the great-circle arc a -> b (shorter
// arc, a and b unit and not antipodal).
double minAngleToArc(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
    const double ends = std::min(angleBetween(p, a), angleBetween(p, b));
    const glm::dvec3 n = glm::cross(a, b);
    const double nl = glm::length(n);
    if (nl < 1e-12) {
        return ends;
    }
    const glm::dvec3 nh = n / nl;
    const glm::dvec3 q = p - glm::dot(p, nh) * nh;  // p's foot on the circle's plane
    const double ql = glm::length(q);
    if (ql < 1e-12) {
        return ends;  // p is a pole of the circle: every point is at pi/2
    }
    const glm::dvec3 qh = q / ql;
    // The foot point is on the arc when it lies between a and b (same turning sense).
    if (glm::dot(glm::cross(a, qh), nh) >= 0.0 && glm::dot(glm::cross(qh, b), nh) >= 0.0) {
        return std::min(ends, std::atan2(std::abs(glm::dot(p, nh)), ql));
    }
    return ends;
}

// Smallest angle between `p` and the cone of pixel-centre rays: 0 inside, else the minimum
// over the four edges of the rectangle of pixel centres (great-circle arcs).
double minAngleToScreen(const CameraBasis& b, const glm::dvec3& p) {
    if (insidePixelCentres(b, p)) {
        return 0.0;
    }
    const std::array<glm::dvec3, 4> corners{
        rayAtNdc(b, -b.ndcX, -b.ndcY), rayAtNdc(b, b.ndcX, -b.ndcY), rayAtNdc(b, b.ndcX, b.ndcY),
        rayAtNdc(b, -b.ndcX, b.ndcY)};
    double best = kPiD;
    for (size_t i = 0; i < 4; ++i) {
        best = std::min(best, minAngleToArc(p, corners[i], corners[(i + 1) % 4]));
    }
    return best;
}

// Smallest arc [start, start + span] containing every angle in `angles`: the complement of
// the largest gap between neighbours on the circle.
void smallestArc(std::vector<double> angles, double& start, double& span) {
    std::sort(angles.begin(), angles.end());
    const size_t n = angles.size();
    double bestGap = angles.front() + kTwoPi - angles.back();  // the wrap-around gap
    size_t bestAfter = 0;                                      // first angle after the gap
    for (size_t i = 1; i < n; ++i) {
        const double gap = angles[i] - angles[i - 1];
        if (gap > bestGap) {
            bestGap = gap;
            bestAfter = i;
        }
    }
    start = angles[bestAfter];
    span = kTwoPi - bestGap;
}

// Pixel-centre samples of the screen: every boundary pixel and an interior grid of about
// 64 x 64 pixels (`stride` apart).
template <typename Visit>
void visitScreenSamples(uint32_t width, uint32_t height, uint32_t stride, Visit&& visit) {
    for (uint32_t x = 0; x < width; ++x) {
        visit(x, 0u);
        visit(x, height - 1);
    }
    for (uint32_t y = 0; y < height; ++y) {
        visit(0u, y);
        visit(width - 1, y);
    }
    for (uint32_t y = 0; y < height; y += stride) {
        for (uint32_t x = 0; x < width; x += stride) {
            visit(x, y);
        }
    }
}

// The largest end coordinate (gamma, or h) of a light ray that meets the box, or infinity
// when that is not known to be below pi. Every occluder lies in the box, so a light ray past
// it meets none: every column beyond is lit along its whole length. Point and spot lights:
// the angle at the light between the eye and a point p; for an angle below pi / 2 the points
// within it form a convex cone, which holds the box when it holds the box's corners, so the
// largest corner angle is the bound (the light inside the box, or a corner at pi / 2 or more:
// none). Directional: h is the distance from the line through the eye along l, a convex
// function, so the largest corner distance is the bound.
double lightRaysMeetingTheBounds(const EpipolarSetup& s, const scene::Bounds& bounds) {
    const double none = std::numeric_limits<double>::infinity();
    if (bounds.empty) {
        return none;
    }
    const auto inside = [&](const glm::dvec3& p) {
        return glm::all(glm::greaterThanEqual(p, bounds.min)) &&
               glm::all(glm::lessThanEqual(p, bounds.max));
    };
    if (!s.directional && (inside(s.lightPosition) || s.eye == s.lightPosition)) {
        return none;
    }
    double largest = 0.0;
    for (const glm::dvec3& p : scene::corners(bounds)) {
        largest = std::max(
            largest, s.directional ? glm::length(glm::cross(p - s.eye, s.l))
                                   : angleBetween(s.eye - s.lightPosition, p - s.lightPosition));
    }
    return !s.directional && largest >= 0.5 * kPiD ? none : largest;
}

// The knee of the columns. Past boundsEndMax no light ray meets an occluder, so the columns
// there are lit from end to end and hold no shadow edge to resolve: only the smooth kernel's
// sums, exact at every column edge. They are `ratio` times wider, and the columns before get
// the rest: a room whose window shows the fog around the light outside (window_room:
// boundsEndMax 0.84 of a 3.1 rad range) gets most columns on the light rays into the room.
// The knee sits on a column edge, so every column is linear in gamma (or h) and P between two
// edges stays one linear blend.
void placeColumns(EpipolarSetup& s, double ratio) {
    const double inner = s.boundsEndMax;
    const double outer = s.columnMax - inner;
    const double columns = static_cast<double>(s.columns);
    const double equal = s.columnMax / columns;
    s.columnMap = {
        .width = equal, .kneeColumn = columns, .kneeEnd = s.columnMax, .outerWidth = equal};
    if (ratio <= 1.0 || !(outer > 1e-3 * s.columnMax) || !(inner > 1e-3 * s.columnMax) ||
        s.columns < 2) {
        return;
    }
    // Widths w (inside) and ratio w (outside) that fill the columns, then the knee rounded
    // to an edge and both widths made exact for it.
    const double width = (inner + outer / ratio) / columns;
    const double knee = std::clamp(std::round(inner / width), 1.0, columns - 1.0);
    s.columnMap = {.width = inner / knee,
                   .kneeColumn = knee,
                   .kneeEnd = inner,
                   .outerWidth = outer / (columns - knee)};
}

}  // namespace

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

EpipolarFrame<double> EpipolarSetup::frame() const {
    EpipolarFrame<double> f;
    f.l = l;
    f.u1 = u1;
    f.u2 = u2;
    f.lightDistance = lightDistance;
    f.alphaStart = alphaStart;
    f.alphaSpan = alphaSpan;
    f.slices = slices;
    f.columns = columns;
    f.columnMap = columnMap;
    f.fullCircle = fullCircle;
    f.directional = directional;
    return f;
}

EpipolarFrame<float> EpipolarSetup::frameFloat() const {
    EpipolarFrame<float> f;
    f.l = glm::vec3(l);
    f.u1 = glm::vec3(u1);
    f.u2 = glm::vec3(u2);
    f.lightDistance = static_cast<float>(lightDistance);
    f.alphaStart = static_cast<float>(alphaStart);
    f.alphaSpan = static_cast<float>(alphaSpan);
    f.slices = static_cast<float>(slices);
    f.columns = static_cast<float>(columns);
    f.columnMap = columnMap.as<float>();
    f.fullCircle = fullCircle;
    f.directional = directional;
    return f;
}

EpipolarSetup makeEpipolarSetup(const scene::Scene& scene, uint32_t width, uint32_t height,
                                const MinmaxSettings& settings) {
    validateMinmaxSettings(settings);
    if (width == 0 || height == 0) {
        fail("makeEpipolarSetup: image size {}x{}", width, height);
    }
    const scene::Camera& camera = scene.camera;
    EpipolarSetup s;
    s.width = width;
    s.height = height;
    s.slices = settings.slices;
    s.epipoleAngle = settings.epipoleAngle;
    s.eye = camera.position;
    s.directional = scene.light.type == scene::LightType::Directional;
    s.columns = columnsFor(settings, s.directional);
    const CameraBasis basis = cameraBasis(camera, width, height);

    // 1. The axis l and the frame around it.
    if (s.directional) {
        s.l = -glm::normalize(scene.light.direction);
    } else {
        s.lightPosition = scene.light.position;
        const glm::dvec3 toLight = scene.light.position - camera.position;
        const double length = glm::length(toLight);
        const double sceneScale =
            std::max(camera.zfar,
                     scene.bounds.empty ? 0.0 : glm::length(scene.bounds.max - scene.bounds.min));
        s.lightDistance = std::max(length, kMinLightDistanceFraction * sceneScale);
        // An eye exactly at the light has no axis; any will do, and one across the view keeps
        // the epipole off the screen.
        s.l = length > 0.0 ? toLight / length : camera.up;
    }
    const glm::dvec3 a = std::abs(glm::dot(camera.up, s.l)) < 0.9 ? camera.up : basis.right;
    s.u1 = glm::normalize(glm::cross(s.l, a));
    s.u2 = glm::cross(s.l, s.u1);

    // 2. The alpha arc of the rows.
    s.epipoleOnScreen = insidePixelCentres(basis, s.l);
    s.antiEpipoleOnScreen = insidePixelCentres(basis, -s.l);
    s.fullCircle = s.epipoleOnScreen || s.antiEpipoleOnScreen;
    if (s.fullCircle) {
        s.alphaStart = -kPiD;
        s.alphaSpan = kTwoPi;
    } else {
        // The cone of pixel centres is convex and holds neither l nor -l, so its alphas form
        // an arc whose ends are on its boundary; between two neighbouring boundary centres
        // (a great-circle arc) alpha is monotonic, so the boundary centres give the ends.
        std::vector<double> alphas;
        alphas.reserve(2 * (size_t{width} + height));
        const auto addAlpha = [&](uint32_t x, uint32_t y) {
            const glm::dvec3 v = reference::cameraRayDirection(camera, width, height, x, y);
            alphas.push_back(std::atan2(glm::dot(v, s.u2), glm::dot(v, s.u1)));
        };
        visitScreenSamples(width, height, std::max(width, height), addAlpha);
        double start = 0.0, span = 0.0;
        smallestArc(std::move(alphas), start, span);
        span = std::max(span, 1e-9);
        // Half a row of padding on each side keeps float rounding in the shaders inside.
        const double pad = 0.5 * span / static_cast<double>(settings.slices);
        s.alphaStart = start - pad;
        s.alphaSpan = span + 2.0 * pad;
        if (s.alphaSpan >= kTwoPi) {
            s.fullCircle = true;
            s.alphaStart = -kPiD;
            s.alphaSpan = kTwoPi;
        }
    }

    // 3. The beta range: the angular distance of l (and of -l) to the cone of pixel centres.
    s.betaMin = minAngleToScreen(basis, s.l);
    s.betaMax = kPiD - minAngleToScreen(basis, -s.l);

    // 4. The column range: the largest end coordinate of any pixel, at the far plane. Sampled
    // on the boundary and an interior grid, refined at pixel resolution around the best
    // sample, then bounded by the analytic limit (pi - betaMin for gamma, the corner ray's
    // far-plane length for h) with 0.1% of headroom. The same for the rays cut where they
    // leave the scene's bounds: the knee of the columns (below).
    const auto endAfter = [&](const glm::dvec3& v, double d) {
        const double sinBeta = glm::length(glm::cross(v, s.l));
        if (s.directional) {
            return d * sinBeta;
        }
        return std::atan2(d * sinBeta, s.lightDistance - d * glm::dot(v, s.l));
    };
    const auto farEnd = [&](uint32_t x, uint32_t y) {
        const glm::dvec3 v = reference::cameraRayDirection(camera, width, height, x, y);
        return endAfter(v, reference::farPlaneDistance(camera, v));
    };
    const uint32_t stride = std::max(1u, std::max(width, height) / 64);
    const auto largest = [&](auto&& endAt) {
        double best = 0.0;
        uint32_t bestX = 0, bestY = 0;
        visitScreenSamples(width, height, stride, [&](uint32_t x, uint32_t y) {
            const double e = endAt(x, y);
            if (e > best) {
                best = e;
                bestX = x;
                bestY = y;
            }
        });
        for (uint32_t y = bestY > stride ? bestY - stride : 0;
             y <= std::min(height - 1, bestY + stride); ++y) {
            for (uint32_t x = bestX > stride ? bestX - stride : 0;
                 x <= std::min(width - 1, bestX + stride); ++x) {
                best = std::max(best, endAt(x, y));
            }
        }
        return best;
    };
    const double best = largest(farEnd);
    s.farDistanceMax = reference::farPlaneDistance(camera, rayAtNdc(basis, basis.ndcX, basis.ndcY));
    double bound = 0.0;
    if (s.directional) {
        bound = s.farDistanceMax;
    } else {
        bound = kPiD - s.betaMin;
    }
    // A spot light: a light ray at gamma makes at least |gamma - psi| with the spot axis
    // (psi: the axis's angle to the light -> eye direction; a triangle inequality on the
    // sphere), so no light leaves the light beyond gamma = psi + outer cone. Columns past it
    // would hold nothing: stopping there spends every column on the light (colonnade: 0.78 of
    // a 2.3 rad range, 3x the resolution; the error falls with the column width).
    if (scene.light.type == scene::LightType::Spot &&
        glm::length(scene.light.position - camera.position) > 0.0) {
        const glm::dvec3 axis = glm::normalize(scene.light.direction);
        const double psi = std::atan2(glm::length(glm::cross(-s.l, axis)), glm::dot(-s.l, axis));
        s.spotGammaLimit = psi + scene.light.outerConeAngle + kSpotGammaMargin;
        bound = std::min(bound, s.spotGammaLimit);
    }
    s.columnMax =
        std::max(std::min(best * 1.001, bound), 1e-9 * (s.directional ? camera.zfar : 1.0));
    s.boundsEndMax = std::min(lightRaysMeetingTheBounds(s, scene.bounds) * 1.001, s.columnMax);
    placeColumns(s, settings.outerColumnRatio);
    return s;
}

double rowAlpha(const EpipolarSetup& setup, uint32_t row) {
    return setup.alphaStart +
           (static_cast<double>(row) + 0.5) / static_cast<double>(setup.slices) * setup.alphaSpan;
}

double columnCentre(const EpipolarSetup& setup, uint32_t column) {
    return setup.columnMap.end(static_cast<double>(column) + 0.5);
}

glm::dvec3 sliceDirection(const EpipolarSetup& setup, double alpha) {
    return std::cos(alpha) * setup.u1 + std::sin(alpha) * setup.u2;
}

glm::dvec3 lightRayDirection(const EpipolarSetup& setup, double alpha, double gamma) {
    return -setup.l * std::cos(gamma) + sliceDirection(setup, alpha) * std::sin(gamma);
}

}  // namespace vs::minmax
