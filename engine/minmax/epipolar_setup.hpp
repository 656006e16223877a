#pragma once
// The epipolar frame of one rendered frame (algorithm.md sections 2 and 7): the axis l from
// the eye towards the light, the slice angle alpha around it, the rows of the rectified map
// (only the alpha arc the screen uses), and the range of the columns (gamma at the light for
// point and spot lights, the perpendicular offset h for a directional light).
//
// The per-pixel functions are templates so that the CPU emulation runs them in float, as the
// GPU shaders do, and tests in double.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/glm.hpp>

#include "minmax/minmax_settings.hpp"
#include "scene/scene.hpp"

namespace vs::minmax {

inline constexpr double kTwoPi = 6.283185307179586476925;
inline constexpr double kPiD = 3.141592653589793238463;
/// The light distance D is kept at least this fraction of the scene scale (the larger of the
/// geometry's diagonal and the camera's far plane): at D = 0 the epipolar frame is undefined.
inline constexpr double kMinLightDistanceFraction = 1e-6;
/// Radians past a spot light's outer cone that its columns still cover (float rounding).
inline constexpr double kSpotGammaMargin = 1e-3;

/// Where the columns lie (engine/minmax/README.md, "Columns"): [0, kneeColumn) are `width`
/// wide and end at kneeEnd = kneeColumn * width; the rest are outerWidth wide (no knee:
/// kneeColumn = columns, outerWidth = width). The shaders' columnEnd and columnCoordinate
/// (minmax/minmax.glsl) are the two functions below.
template <typename Real>
struct ColumnMapping {
    Real width = 1;
    Real kneeColumn = 1;
    Real kneeEnd = 1;
    Real outerWidth = 1;

    /// The end coordinate (gamma or h) at continuous column coordinate x.
    Real end(Real x) const {
        return x < kneeColumn ? x * width : kneeEnd + (x - kneeColumn) * outerWidth;
    }
    /// The column coordinate of end coordinate e, end's inverse (not clamped).
    Real coordinate(Real e) const {
        return e < kneeEnd ? e / width : kneeColumn + (e - kneeEnd) / outerWidth;
    }
    template <typename Other>
    ColumnMapping<Other> as() const {
        return {Other(width), Other(kneeColumn), Other(kneeEnd), Other(outerWidth)};
    }
    bool operator==(const ColumnMapping&) const = default;
};

/// What a pixel's computations need of the frame; the GPU's uniforms are EpipolarFrame<float>.
template <typename Real>
struct EpipolarFrame {
    glm::vec<3, Real> l{0, 0, 1};   ///< unit, eye -> light (directional: against the light)
    glm::vec<3, Real> u1{1, 0, 0};  ///< unit, perpendicular to l
    glm::vec<3, Real> u2{0, 1, 0};  ///< cross(l, u1)
    Real lightDistance = 1;         ///< D (point/spot); unused for directional
    Real alphaStart = 0;            ///< row r covers alpha in alphaStart + [r, r+1) * span/slices
    Real alphaSpan = Real(kTwoPi);
    Real slices = 1;  ///< as a number: the shaders compute indices in float
    Real columns = 1;
    ColumnMapping<Real> columnMap;
    bool fullCircle = true;  ///< every alpha occurs: rows wrap around
    bool directional = false;
};

struct EpipolarSetup {
    uint32_t width = 0, height = 0;  ///< image the setup is for
    uint32_t slices = 0, columns = 0;
    bool directional = false;
    glm::dvec3 eye{0.0};            ///< E, the camera position
    glm::dvec3 lightPosition{0.0};  ///< x_L (point/spot)
    double lightDistance = 0.0;     ///< D, clamped (kMinLightDistanceFraction); 0 if directional
    glm::dvec3 l{0, 0, 1}, u1{1, 0, 0}, u2{0, 1, 0};
    double alphaStart = 0.0;  ///< the padded arc of alpha that the rows cover
    double alphaSpan = kTwoPi;
    bool fullCircle = true;
    bool epipoleOnScreen = false;          ///< l inside the frustum of pixel centres
    bool antiEpipoleOnScreen = false;      ///< -l inside it (light behind the camera)
    double betaMin = 0.0, betaMax = kPiD;  ///< beta over the cone of pixel-centre rays
    /// gamma_max (point/spot) or h_max (directional): the largest end coordinate any pixel
    /// can have (far-plane length): the columns cover [0, columnMax].
    double columnMax = 1.0;
    /// The largest end coordinate of a light ray that meets the scene's bounds (every occluder
    /// lies inside them), at most columnMax: the columns past it are lit from end to end.
    /// columnMax without geometry, with the light inside the bounds, or when a bounds corner
    /// is pi / 2 or more from the eye as seen from the light.
    double boundsEndMax = 1.0;
    /// Spot lights: no light ray beyond this gamma is in the cone (psi + outer cone angle +
    /// kSpotGammaMargin), and columnMax stops there; infinite otherwise.
    double spotGammaLimit = std::numeric_limits<double>::infinity();
    /// Columns [0, kneeColumn) cover [0, kneeEnd], the other columns - kneeColumn cover
    /// [kneeEnd, columnMax], settings.outerColumnRatio times wider (equal widths when
    /// kneeColumn == columns).
    ColumnMapping<double> columnMap;
    /// The longest camera ray: the far-plane distance of the corner pixels' rays.
    double farDistanceMax = 1.0;
    double epipoleAngle = 0.0;  ///< copied from the settings

    EpipolarFrame<double> frame() const;
    EpipolarFrame<float> frameFloat() const;
};

EpipolarSetup makeEpipolarSetup(const scene::Scene& scene, uint32_t width, uint32_t height,
                                const MinmaxSettings& settings);

/// Row r's alpha (its centre): alphaStart + (r + 0.5) / slices * alphaSpan.
double rowAlpha(const EpipolarSetup& setup, uint32_t row);
/// Column j's centre coordinate (gamma or h): columnMap.end(j + 0.5).
double columnCentre(const EpipolarSetup& setup, uint32_t column);
/// w(alpha) = cos(alpha) u1 + sin(alpha) u2: the slice's direction perpendicular to l.
glm::dvec3 sliceDirection(const EpipolarSetup& setup, double alpha);
/// Unit direction from the light of the light ray (alpha, gamma): -l cos(gamma) + w sin(gamma).
glm::dvec3 lightRayDirection(const EpipolarSetup& setup, double alpha, double gamma);

/// The epipolar coordinates of one camera ray (unit direction v) that ends at distance d.
template <typename Real>
struct PixelCoordinates {
    Real alpha = 0;  ///< atan2(v.u2, v.u1)
    Real beta = 0;   ///< angle between v and l, as atan2(|v x l|, v.l) (accurate near 0, pi)
    Real sinBeta = 0;
    Real cosBeta = 1;
    Real row = 0;  ///< continuous row coordinate: row r's centre is at r + 0.5
    /// gamma_end = atan2(d sin(beta), D - d cos(beta)) (point/spot) or h_end = d sin(beta)
    /// (directional), not clamped to columnMax.
    Real end = 0;
};

/// Continuous row coordinate of `alpha`: mod(alpha - alphaStart, 2 pi) / alphaSpan * slices.
/// Outside a partial arc (float rounding only) the nearer end of the arc is used.
template <typename Real>
Real rowCoordinate(const EpipolarFrame<Real>& f, Real alpha) {
    const Real twoPi = Real(kTwoPi);
    Real x = alpha - f.alphaStart;
    x = x - twoPi * std::floor(x / twoPi);  // GLSL mod(): [0, 2 pi)
    if (!f.fullCircle && x > f.alphaSpan) {
        x = (x - f.alphaSpan) < (twoPi - x) ? f.alphaSpan : Real(0);
    }
    return x / f.alphaSpan * f.slices;
}

/// The row a pixel reads (nearest slice): floor of the row coordinate, wrapped on a full
/// circle and clamped otherwise. Returned as a number, as the shader computes it.
template <typename Real>
Real nearestRow(const EpipolarFrame<Real>& f, Real rowCoord) {
    Real r = std::floor(rowCoord);
    if (f.fullCircle) {
        r = r - f.slices * std::floor(r / f.slices);
    }
    return std::clamp(r, Real(0), f.slices - Real(1));
}

/// Where a ray at angle beta from l ends after distance d: its gamma (the angle at the light
/// between the eye and the end point), or for a directional light its h = d sin beta.
template <typename Real>
Real rayEnd(const EpipolarFrame<Real>& f, Real sinBeta, Real cosBeta, Real d) {
    return f.directional ? d * sinBeta : std::atan2(d * sinBeta, f.lightDistance - d * cosBeta);
}

template <typename Real>
PixelCoordinates<Real> pixelCoordinates(const EpipolarFrame<Real>& f, const glm::vec<3, Real>& v,
                                        Real d) {
    PixelCoordinates<Real> p;
    p.cosBeta = glm::dot(v, f.l);
    p.sinBeta = glm::length(glm::cross(v, f.l));
    p.beta = std::atan2(p.sinBeta, p.cosBeta);
    p.alpha = std::atan2(glm::dot(v, f.u2), glm::dot(v, f.u1));
    p.row = rowCoordinate(f, p.alpha);
    p.end = rayEnd(f, p.sinBeta, p.cosBeta, d);
    return p;
}

/// Angle between unit vectors, accurate over [0, pi].
double angleBetween(const glm::dvec3& a, const glm::dvec3& b);

}  // namespace vs::minmax
