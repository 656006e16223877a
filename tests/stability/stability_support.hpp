#pragma once
// Helpers of the stability suite (issue 5, algorithm.md section 11): variants of the shipped
// scenes with the camera, light and medium moved to the hard cases, scenes scaled as a whole,
// and the renders every case compares.

#include <functional>
#include <string>

#include <glm/glm.hpp>

#include "image/float_image.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "support/shipped_scenes.hpp"

namespace vs::test::stability {

// A shipped scene: vs::test::shipped (support/shipped_scenes.hpp).

/// The unit direction from the eye towards the light: l of algorithm.md section 2 (for a
/// directional light, against the direction it travels).
glm::dvec3 towardsLight(const scene::Scene& scene);

/// Turns the camera in place so that the world direction `dir` is seen at NDC (x, y) of an
/// image of `aspect` (x right, y up; |x| = 1 is the screen edge). The rotation is the smallest
/// from looking along `dir`, so the camera keeps its roll.
void aimDirectionAt(scene::Camera& camera, const glm::dvec3& dir, double ndcX, double ndcY,
                    double aspect);

/// The epipole (the light's projection) at NDC (x, y).
void aimEpipoleAt(scene::Scene& scene, double ndcX, double ndcY, double aspect);
/// The anti-epipole (the point opposite the light) at NDC (x, y): the light is behind the eye.
void aimAntiEpipoleAt(scene::Scene& scene, double ndcX, double ndcY, double aspect);

/// The eye `distance` from a spot light and `angle` off its axis, on the side of the world's
/// +y (above a floor), looking at the light.
scene::Scene eyeAroundSpotAxis(scene::Scene scene, double distance, double angle);

/// The camera's right and up vectors (unit, right = forward x up).
glm::dvec3 cameraRight(const scene::Camera& camera);

/// Scales the whole scene by `k`: vertices, bounds, camera position and clip planes, light
/// position, and divides sigma_s and sigma_a by k, so every optical depth stays the same. The
/// radiance of a point or spot light then scales by 1 / k^2 (I0 / d^2 with the same I0 and
/// d^2 times k^2; sigma_s ds is unchanged); a directional light's by 1.
void scaleScene(scene::Scene& scene, double k);
/// The factor scaleScene(k) multiplies the scatter image by.
double radianceScale(const scene::Scene& scene, double k);

/// Sets the medium so that sigma_t times `length` is `opticalDepth`, with albedo `albedo`
/// (sigma_s / sigma_t), g kept (0 without a medium).
void setOpticalDepth(scene::Scene& scene, double opticalDepth, double length, double albedo);

/// |eye - light| (point and spot).
double lightDistance(const scene::Scene& scene);

/// A scatter (or other AOV) render with small defaults: the method, the size and the AOV.
render::RenderSettings settingsFor(render::Method method, uint32_t width, uint32_t height,
                                   render::Aov aov = render::Aov::Scatter,
                                   fg::PassForm path = fg::PassForm::Fragment);

/// Pixel (x, y) of `image` times `factor`, every sample: for comparing scaled scenes.
FloatImage scaled(const FloatImage& image, double factor);

/// The relative L1 change between two frames of a sweep, sum |b - a| / sum |a| (0 when both
/// are black).
double frameChange(const FloatImage& a, const FloatImage& b);

/// A grate of `bars` parallel bars, each `barWidth` wide with gaps as wide, centred in the plane
/// z = 0 over a floor at z = -3, lit from above by a light of `type` at (0, 0, 3) (spot cone
/// 0.6 rad), seen from below across the shafts: rays with many lit/shadow changes.
scene::Scene denseGrateScene(scene::LightType type, int bars, double barWidth);

/// Reads VOLSHADOW_SWEEP_SIZE ("WxH"), or returns the default.
void sweepSize(uint32_t& width, uint32_t& height, uint32_t defaultWidth, uint32_t defaultHeight);

}  // namespace vs::test::stability
