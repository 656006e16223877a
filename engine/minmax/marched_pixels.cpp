#include "minmax/marched_pixels.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "minmax/epipolar_setup.hpp"
#include "minmax/scattering_tables.hpp"
#include "reference/camera_rays.hpp"

namespace vs::minmax {

namespace {

// Cells of kCell x kCell pixel centres: small enough that few are left to visit near the
// epipole, large enough that the corner rays cost little against the pixels they clear.
constexpr uint32_t kCell = 8;

struct Frame {
    scene::Camera camera;
    EpipolarFrame<double> epipolar;
};

Frame frameOf(const MarchedPixelQuery& q) {
    Frame f;
    f.camera.forward = q.forward;
    f.camera.up = q.up;
    f.camera.yfov = q.yfov;
    f.camera.zfar = q.zfar;
    f.epipolar.l = q.l;
    f.epipolar.lightDistance = q.lightDistance;
    f.epipolar.directional = q.directional;
    return f;
}

double farDistance(const MarchedPixelQuery& q, const glm::dvec3& v) {
    return q.zfar / std::max(glm::dot(v, q.forward), 1e-6);
}

bool pixelMarched(const MarchedPixelQuery& q, const Frame& f, const glm::dvec3& v) {
    const double far = farDistance(q, v);
    const PixelCoordinates<double> p = pixelCoordinates(f.epipolar, v, far);
    if (p.beta < q.angle || kPiD - p.beta < q.angle || p.end < q.shortRay) {
        return true;
    }
    return tailAttenuationChange(q.lightDistance, p.sinBeta, p.cosBeta, p.end, far, q.tailThreshold,
                                 q.sigmaT) > 0.99 * kTailAttenuationChange;
}

double endAt(const Frame& f, double beta, double d) {
    return rayEnd(f.epipolar, std::sin(beta), std::cos(beta), d);
}

// Whether no pixel whose ray lies within `delta` of every corner ray can be marched. Each
// criterion's quantity is bounded over beta in [betaLo, betaHi] and the far distance d in
// [zfar, dHi]: the ray's end (gamma, or h) grows with d and, over beta, rises then falls, so
// its least value is at an end of the beta range with d = zfar; the angle at the far end,
// pi - beta - gamma, falls with d and also rises then falls over beta, so its least value is
// at an end of the beta range with d = dHi.
bool cellCleared(const MarchedPixelQuery& q, const Frame& f, const std::array<glm::dvec3, 4>& v) {
    double delta = 0.0;
    for (size_t i = 0; i < v.size(); ++i) {
        for (size_t j = i + 1; j < v.size(); ++j) {
            delta = std::max(delta, angleBetween(v[i], v[j]));
        }
    }
    delta += 1e-9;  // the corners' own rounding
    double betaMax = 0.0, betaMin = kPiD, cosMin = 1.0;
    for (const glm::dvec3& c : v) {
        const double beta = angleBetween(c, q.l);
        betaMax = std::max(betaMax, beta);
        betaMin = std::min(betaMin, beta);
        cosMin = std::min(cosMin, glm::dot(c, q.forward));
    }
    // Every ray of the cell is within delta of every corner's: beta >= each corner's - delta.
    const double betaLo = std::max(0.0, betaMax - delta);
    const double betaHi = std::min(kPiD, betaMin + delta);
    if (betaLo < q.angle || kPiD - betaHi < q.angle) {
        return false;
    }
    if (std::min(endAt(f, betaLo, q.zfar), endAt(f, betaHi, q.zfar)) < q.shortRay) {
        return false;
    }
    if (q.tailThreshold > 0.0 && !q.directional) {
        // The largest far distance is at a corner: the angle from the view axis is.
        const double dHi = q.zfar / std::max(cosMin, 1e-6);
        const auto angleAtEnd = [&](double beta) { return kPiD - beta - endAt(f, beta, dHi); };
        if (std::min(angleAtEnd(betaLo), angleAtEnd(betaHi)) < q.tailThreshold) {
            return false;
        }
    }
    return true;
}

/// Grows `rect` to hold pixel (x, y).
void include(PixelRect& rect, uint32_t x, uint32_t y) {
    if (rect.empty()) {
        rect = {x, y, x + 1, y + 1};
        return;
    }
    rect = {std::min(rect.x0, x), std::min(rect.y0, y), std::max(rect.x1, x + 1),
            std::max(rect.y1, y + 1)};
}

}  // namespace

PixelRect marchedPixelBoundsByPixel(const MarchedPixelQuery& q) {
    const Frame f = frameOf(q);
    PixelRect rect;
    for (uint32_t y = 0; y < q.height; ++y) {
        for (uint32_t x = 0; x < q.width; ++x) {
            const glm::dvec3 v = reference::cameraRayDirection(f.camera, q.width, q.height, x, y);
            if (pixelMarched(q, f, v)) {
                include(rect, x, y);
            }
        }
    }
    return rect;
}

PixelRect marchedPixelBounds(const MarchedPixelQuery& q) {
    const Frame f = frameOf(q);
    const auto ray = [&](uint32_t x, uint32_t y) {
        return reference::cameraRayDirection(f.camera, q.width, q.height, x, y);
    };
    PixelRect rect;
    for (uint32_t y0 = 0; y0 < q.height; y0 += kCell) {
        const uint32_t y1 = std::min(y0 + kCell, q.height) - 1;
        for (uint32_t x0 = 0; x0 < q.width; x0 += kCell) {
            const uint32_t x1 = std::min(x0 + kCell, q.width) - 1;
            if (cellCleared(q, f, {ray(x0, y0), ray(x1, y0), ray(x0, y1), ray(x1, y1)})) {
                continue;
            }
            for (uint32_t y = y0; y <= y1; ++y) {
                for (uint32_t x = x0; x <= x1; ++x) {
                    // A pixel inside the rectangle already cannot grow it.
                    const bool inside = x >= rect.x0 && x < rect.x1 && y >= rect.y0 && y < rect.y1;
                    if (!inside && pixelMarched(q, f, ray(x, y))) {
                        include(rect, x, y);
                    }
                }
            }
        }
    }
    return rect;
}

}  // namespace vs::minmax
