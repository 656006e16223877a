#pragma once
// Small scenes built in code for tests that must not depend on the shipped glTF files.

#include "scene/scene.hpp"

namespace vs::test {

/// A square occluder of side `side` in the plane z = 0 centred on the origin, lit from +z by
/// a light of `type` (point and spot at (0, 0, 3), directional travelling along -z), seen by
/// a camera at (2.5, 0.3, 1.2) looking at (0, 0, 0.5); a medium with sigma_s 0.2, sigma_a
/// 0.05, g 0.3.
scene::Scene occluderScene(scene::LightType type, double side = 1.0);

/// occluderScene seen from below the occluder, looking up past it at the light: epipole on
/// screen, light shafts around the occluder's shadow.
scene::Scene facingScene(scene::LightType type);

/// occluderScene seen from above the occluder's plane along -x, past the light (in view for
/// point and spot lights: epipole on screen): the occluder and its shadow lie below every
/// point the camera sees, so nothing casts a shadow into the view (effect_detection.hpp).
scene::Scene overOccluderScene(scene::LightType type);

/// Where grateScene's camera looks from.
enum class GrateView {
    Across,  ///< across the shafts: epipole off screen
    Facing,  ///< below the grate, up at the light: epipole on screen
    Away,    ///< above the grate, the light behind: anti-epipole on screen
};

/// A grate of six bars in the plane z = 0 over a floor at z = -3, lit from above by occluderScene's
/// light moved to (0, 0, 2) (spot cone 0.4 / 0.7): light shafts with many lit/shadow changes
/// along each ray.
scene::Scene grateScene(scene::LightType type, GrateView view);

/// No geometry; a point light at (0, 0, -4) in front of a camera at the origin looking down
/// -z; isotropic thin medium.
scene::Scene emptyScene();

/// Appends the quad a, b, c, d (counter-clockwise, uv (0,0) (1,0) (1,1) (0,1)) facing +z as
/// two triangles; the caller sets Scene::draws.
void addQuadFacingZ(scene::Scene& scene, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d);

/// Points the camera along `forward` with +z as the world's up.
void aimCamera(scene::Camera& camera, glm::dvec3 forward);

/// Recomputes Scene::bounds from the vertices.
void updateBounds(scene::Scene& scene);

}  // namespace vs::test
