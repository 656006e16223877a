#pragma once
// Epipolar sampling (engine/minmax/README.md, "Epipolar sampling"; Engelhardt and Dachsbacher,
// I3D 2010): the walk runs at samples along each slice's epipolar line instead of at every
// pixel, and a pixel between two samples of its row whose ray lengths match its own takes their
// value, interpolated in beta. Along a slice's line the in-scattering varies smoothly wherever
// the surface distance does (light shafts run along the lines), so the samples can be far
// apart there; across the lines the rows keep the tree's full resolution.

#include <cstdint>

#include "minmax/epipolar_setup.hpp"

namespace vs::minmax {

/// The frame's samples: `columns` per row of the tree (0: a walk per pixel), sample i of a row
/// at beta = betaStart + i * betaStep.
struct RaySampleGrid {
    uint32_t columns = 0;
    double betaStart = 0.0;
    double betaStep = 0.0;
    /// Pixels: samples that project further than this outside the image serve no pixel's
    /// interpolation (a pixel takes the two samples around its beta, at most a spacing away
    /// at the image centre's pixel angle; the margin allows three for the image's edges, where
    /// a pixel spans a smaller angle) and are not walked.
    double margin = 0.0;
};

/// The samples for `spacing` pixels (MinmaxSettings::sampleSpacing; 0: none) over the beta
/// range of the setup's pixel-centre rays, for a camera of vertical field of view `yfov`.
/// Their count covers that range at the spacing measured at the image centre, at least 2 and
/// at most kMaxTextureSide a row.
RaySampleGrid raySampleGrid(const EpipolarSetup& setup, double yfov, double spacing);

}  // namespace vs::minmax
