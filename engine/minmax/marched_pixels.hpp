#pragma once
// Which pixels of a frame are left to the epipole march, as the rectangle that holds them
// (empty: the pass does not run; else it runs over the rectangle alone).
// The shader decides per pixel in float with the exact thresholds (near the epipole or the
// anti-epipole, a ray too short for the tables, the tail of a strongly attenuating medium);
// the CPU answers with slightly wider ones, so that a pixel the shader leaves to the epipole
// pass never finds that pass culled.
//
// The query holds exactly what the answer depends on, so a frame slot keeps the answer while
// the query is unchanged. The answer is the per-pixel one, found faster: the image is cut
// into cells of pixel centres whose rays lie within the cell's angular diameter of each
// corner's; bounds on beta, on the ray's gamma span and on the angle at its far end clear a
// cell without visiting its pixels, and only the cells they cannot clear are checked pixel
// by pixel.

#include <cstdint>

#include <glm/glm.hpp>

namespace vs::minmax {

struct MarchedPixelQuery {
    // The camera, as cameraRayDirection (reference/camera_rays.hpp) reads it.
    glm::dvec3 forward{0.0, 0.0, -1.0}, up{0.0, 1.0, 0.0};
    double yfov = 0.8, zfar = 100.0;
    uint32_t width = 0, height = 0;
    // The epipolar frame: the direction to the light and its distance.
    glm::dvec3 l{0.0, 0.0, 1.0};
    double lightDistance = 1.0;
    bool directional = false;
    // The widened thresholds.
    double angle = 0.0;          ///< from the epipole and the anti-epipole
    double shortRay = 0.0;       ///< a ray's gamma (directional: h) span
    double tailThreshold = 0.0;  ///< gamma before pi - beta; 0: no tail criterion
    double sigmaT = 0.0;         ///< the largest channel, for the tail's attenuation change
    bool operator==(const MarchedPixelQuery&) const = default;
};

/// Pixels [x0, x1) x [y0, y1) (pixel (x, y) has its centre at x + 0.5, y + 0.5).
struct PixelRect {
    uint32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    uint32_t width() const { return empty() ? 0 : x1 - x0; }
    uint32_t height() const { return empty() ? 0 : y1 - y0; }
    bool operator==(const PixelRect&) const = default;
};

/// The smallest rectangle that holds every pixel the query marches (empty: none), by visiting
/// every pixel (the reference for the fast one).
PixelRect marchedPixelBoundsByPixel(const MarchedPixelQuery& query);

/// The same rectangle, visiting only the pixels of cells the bounds cannot clear. The epipole
/// pass runs over it alone (a scissor, or a dispatch of its size).
PixelRect marchedPixelBounds(const MarchedPixelQuery& query);

}  // namespace vs::minmax
