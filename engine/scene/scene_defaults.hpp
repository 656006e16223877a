#pragma once
// What volshadow supplies when a file lacks it, placed from the scene's bounding sphere
// (boundingSphere(bounds): centre c, radius r) so that a model of any size and position gets
// the same picture: a camera that frames the bounds as model viewers do, a light, and a fog
// (the viewer's starting medium; `volshadow render` adds none). Every distance below is a
// multiple of r, every intensity is scaled with the square of a distance, and every
// coefficient with 1 / r: scaling a model by s about the origin scales camera and light
// positions, znear and zfar by s and gives the same image.

#include <optional>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vs::scene {

/// frameBounds: the vertical field of view, and how far above the horizon the camera sits
/// (it looks at c from +Z, tilted down by this angle).
inline constexpr double kFramingYfov = 0.7853981633974483;       // 45 degrees
inline constexpr double kFramingElevation = 0.3490658503988659;  // 20 degrees
/// znear = d - kFramingDepthSlack r and zfar = d + kFramingDepthSlack r: the sphere's depth
/// range with 1% to spare, so rounding never clips the geometry and rays that meet no surface
/// end just behind the sphere.
inline constexpr double kFramingDepthSlack = 1.01;

/// The camera of a file without one: it looks at the bounding sphere's centre c from the
/// direction (0, sin e, cos e) (e = kFramingElevation: from +Z, a little above), +Y up made
/// orthogonal, yfov = kFramingYfov, at the distance where the sphere just fits both fields of
/// view of an image of this aspect (width / height):
///     d = r / min(sin(yfov / 2), sin(xfov / 2)),  tan(xfov / 2) = aspect tan(yfov / 2),
/// so the sphere's outline touches the top and bottom edges (aspect >= 1) or the left and
/// right edges (aspect < 1) and lies inside the others. Throws vs::Error for an aspect that is
/// not finite and > 0.
Camera frameBounds(const Bounds& bounds, double aspect);

/// defaultLight: the direction from c towards the light (azimuth from +Z towards +X, then
/// elevation above the horizon), its distance in radii, and the irradiance at c.
inline constexpr double kLightAzimuth = 1.0471975511965976;    // 60 degrees
inline constexpr double kLightElevation = 0.7853981633974483;  // 45 degrees
inline constexpr double kLightDistanceRadii = 3.0;
/// Irradiance arriving at c (E of a directional light, I0 / D^2 of a point or spot light at
/// distance D): a white diffuse surface facing the light has radiance E / pi = 2.
inline constexpr double kLightIrradiance = 6.283185307179586;  // 2 pi
/// Spot cones: the inner cone just covers the sphere (sin(inner) = r / D), the outer one is
/// this much wider, so the smooth falloff happens outside the model.
inline constexpr double kSpotOuterOverInner = 1.25;

/// What the command line asks of an added light (--light-position, --light-direction,
/// --light-intensity).
struct LightPlacement {
    std::optional<glm::dvec3> position;   ///< point and spot
    std::optional<glm::dvec3> direction;  ///< the direction the light travels; need not be unit
    std::optional<glm::dvec3> intensity;  ///< I0 (point, spot) or E (directional)
};

/// The light of a file without one, of `type`, white:
/// - position: `placement.position`; else, given `placement.direction` w, c - D w/|w| (the light
///   shines through c along w); else c + D u with u from kLightAzimuth and kLightElevation
///   (above the bounds, to the right of and in front of the framing camera), D =
///   kLightDistanceRadii r.
/// - direction: `placement.direction`; else from the position towards c (-u if they coincide).
///   +Y made orthogonal to it is the light's up (+Z for a light travelling along +-Y).
/// - intensity: `placement.intensity`; else I0 = kLightIrradiance max(|position - c|, r)^2
///   (point, spot), E = kLightIrradiance (directional).
/// - spot cones: sin(inner) = r / |position - c|, outer = kSpotOuterOverInner inner, outer at
///   most kMaxSpotMapHalfAngle (a light inside the sphere gets that widest cone).
/// A directional light keeps the position too (it has no use for it; the viewer shows it there).
/// Throws vs::Error for a placement that is not finite, a zero direction or a negative
/// intensity.
Light defaultLight(LightType type, const Bounds& bounds, const LightPlacement& placement = {});

/// defaultFog: optical depth sigma_t 2r across the bounding sphere, the single-scattering albedo
/// sigma_s / sigma_t, and g: a haze that dims the far side of the model to exp(-0.5) = 0.61 and
/// scatters mostly forward, as the shipped scenes' media do.
inline constexpr double kFogOpticalDepth = 0.5;
inline constexpr double kFogAlbedo = 0.8;
inline constexpr double kFogG = 0.3;

/// The starting medium for a scene without one (the viewer's; the renderer keeps "no medium,
/// no shafts"): grey, sigma_t = kFogOpticalDepth / (2 r), sigma_s = kFogAlbedo sigma_t, sigma_a
/// the rest, g = kFogG.
Medium defaultFog(const Bounds& bounds);

}  // namespace vs::scene
