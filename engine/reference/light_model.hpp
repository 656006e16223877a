#pragma once
// What the light delivers to a point of the medium before visibility is applied: the phase
// function, the spot cone falloff, the projector texture and the point/spot/directional
// incident radiance. The GPU passes implement the same definitions (see README.md).

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "scene/light_projection.hpp"
#include "scene/scene.hpp"

namespace vs::reference {

inline constexpr double kPi = 3.14159265358979323846;

/// Henyey-Greenstein phase function, normalised over the sphere; exactly 1/(4 pi) at g = 0.
/// `cosTheta` is the cosine of the angle between the light's direction of travel and the
/// direction towards the eye (1 = forward scattering).
double henyeyGreenstein(double g, double cosTheta);

/// cos(theta) for light travelling along `travel` (unit) that a camera ray with unit
/// direction `rayDirection` sees: the light must turn from `travel` into -rayDirection.
inline double scatteringCosine(const glm::dvec3& travel, const glm::dvec3& rayDirection) {
    return -glm::dot(travel, rayDirection);
}

/// KHR_lights_punctual smooth spot falloff for a unit direction `w` from the light:
/// clamp(dot(direction, w) * scale + offset, 0, 1)^2. 1 for point and directional lights.
double spotFalloff(const scene::Light& light, const glm::dvec3& w);

/// Bilinear, clamp-to-edge sample of the RGB of `texture` at (u, v), v = 0 on the top row,
/// through texel centres. Outside [0, 1]^2 the result is 0 (a projector casts nothing there).
glm::dvec3 sampleProjectorTexture(const scene::Texture& texture, double u, double v);

/// Everything about the scene's light that the integrand needs, prepared once.
class LightModel {
public:
    explicit LightModel(const scene::Scene& scene);

    const scene::Light& light() const { return light_; }
    bool isDirectional() const { return light_.type == scene::LightType::Directional; }

    /// Angular factor of a point/spot light towards unit direction `w` from the light: spot
    /// falloff times the projector texture (per channel). 1 for a plain point light.
    glm::dvec3 angularFactor(const glm::dvec3& w) const;

    /// Projector texture factor alone (1 when the light has none).
    glm::dvec3 projectorFactor(const glm::dvec3& w) const;

    /// Incident radiance at `x` without visibility (equation (2) of algorithm.md with falloff
    /// and projector): I0 * angularFactor * exp(-sigmaT r) / r^2 for point/spot, E for a
    /// directional light (unattenuated: extinction acts along camera rays only).
    glm::dvec3 incidentRadiance(const glm::dvec3& x, const glm::dvec3& sigmaT) const;

    /// Direction the light travels at `x` (unit).
    glm::dvec3 travelDirection(const glm::dvec3& x) const;

    /// Normals of the planes through the light where the projector's bilinear filter has a
    /// kink (the texel centre columns u = (i + 0.5) / W and rows v = (j + 0.5) / H); empty
    /// without a projector. A ray crossing one of them is cut there for the quadrature.
    const std::vector<glm::dvec3>& projectorKinkPlanes() const { return kinkPlanes_; }

    /// Spot only: cosines of the inner and outer cone angles (the falloff's kinks).
    double cosInner() const { return cosInner_; }
    double cosOuter() const { return cosOuter_; }

private:
    scene::Light light_;
    double cosInner_ = 1.0;
    double cosOuter_ = 0.0;
    std::optional<scene::Texture> texture_;  ///< spot projector (a copy: no scene lifetime tie)
    std::optional<scene::LightProjection> projection_;  ///< frame of the projector
    std::vector<glm::dvec3> kinkPlanes_;
};

}  // namespace vs::reference
