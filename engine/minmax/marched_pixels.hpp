#pragma once
// Whether any pixel of a frame is left to the epipole march (and so whether that pass runs).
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

/// The exact per-pixel answer, by visiting every pixel (the reference for the fast one).
bool anyPixelMarchedByPixel(const MarchedPixelQuery& query);

/// The same answer, visiting only the pixels of cells the bounds cannot clear.
bool anyPixelMarched(const MarchedPixelQuery& query);

}  // namespace vs::minmax
