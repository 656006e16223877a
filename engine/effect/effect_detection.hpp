#pragma once
// Which effects a frame has, decided before its graph is built, so that the graph holds only
// the passes of the effects that exist (docs/architecture.md, "Simulate only what the scene
// calls for"). The tests built for each rule are tests/gpu/effect_culling_test.cpp.

#include <vector>

#include "scene/scene.hpp"

namespace vs::effect {

/// Boxes round runs of the scene's triangles (kTrianglesPerCasterBox each, in index order,
/// which keeps a mesh's neighbouring triangles together), made once per scene: what the
/// shadow test checks against each frame's volume instead of every triangle.
class CasterBoxes {
public:
    static constexpr size_t kTrianglesPerCasterBox = 256;

    explicit CasterBoxes(const scene::Scene& scene);

    const std::vector<scene::Bounds>& boxes() const { return boxes_; }

private:
    std::vector<scene::Bounds> boxes_;
};

struct Effects {
    /// Some medium scatters (sigma_s > 0 in a channel): without it no scattering pass runs,
    /// and a medium that only absorbs leaves the composite its transmittance.
    bool scattering = false;
    /// Something may cast a shadow into the light's view of the visible volume: without it
    /// there is no shadow map, and the min-max method lights each ray over its whole length
    /// in one pass (no rectified map, no tree).
    bool shadows = false;
};

/// Whether `medium` scatters at all (sigma_s > 0 in some channel).
bool scatters(const scene::Medium& medium);

/// The effects of a frame of `scene` at `aspect` = width / height. The shadow test is
/// conservative: it may find a shadow that no pixel shows, never miss one. A light's ray to
/// a visible point can be blocked only by geometry inside the convex hull of the light and
/// the visible volume (the camera's view pyramid out to zfar; for a directional light, that
/// pyramid swept towards the light), and, for a spot light, inside its cone; a caster box
/// outside a face plane of that hull, or clear of the cone, blocks nothing. A projector
/// texture always counts as shadowed: the unshadowed passes have no texture lookup.
Effects detectEffects(const scene::Scene& scene, const CasterBoxes& casters, double aspect);

}  // namespace vs::effect
