#pragma once
// Epipolar rectification of the shadow map (algorithm.md section 4, directional: section 7):
// one row per slice alpha, one column per light angle gamma (or offset h), each texel the
// angle S such that a point of the slice at camera angle beta is lit iff S > beta.
//
// Layouts: s is R32F, width columns, height slices, texel (j, r) = S(alpha_r, centre of column
// j). t (textured lights only) is RGBA32F of the same size: T = spot falloff * projector colour
// of the light ray (alpha_r, gamma_j), A = 0. Row r's alpha = alphaStart + (r + 0.5) / slices
// * alphaSpan, column j's centre = columnMap.end(j + 0.5) (epipolar_setup.hpp).

#include <cstdint>
#include <span>
#include <vector>

#include "minmax/epipolar_setup.hpp"
#include "reference/light_model.hpp"
#include "scene/light_projection.hpp"
#include "scene/scene.hpp"

namespace vs::minmax {

/// A light shadow map in the layout of scene/light_projection.hpp.
struct ShadowMapView {
    const scene::LightProjection* projection = nullptr;
    uint32_t size = 0;
    std::span<const float> texels;  ///< faces * size * size distances
};

struct RectifiedMap {
    uint32_t slices = 0, columns = 0;
    std::vector<float> s;  ///< slices x columns
    std::vector<float> t;  ///< slices x columns x RGBA, empty for untextured lights
    bool textured() const { return !t.empty(); }
};

/// S for a light ray from the light (point/spot) with unit direction `dir` (float, as the
/// shader builds it) at angle gamma from -l: atan2(t sin g, D - t cos g), t the biased
/// occluder distance (scene::litByShadowMap's comparison), pi where the map has no occluder,
/// 0 outside a spot map.
float rectifiedAngle(const ShadowMapView& map, const EpipolarFrame<float>& frame,
                     const glm::vec3& dir, float gamma);

/// S for the directional light line E + h w + u l: atan2(h, u_occ), u_occ the occluder's
/// coordinate along l from the eye; pi where nothing occludes (or off the map).
float rectifiedAngleDirectional(const ShadowMapView& map, const EpipolarFrame<float>& frame,
                                const glm::vec3& eye, const glm::vec3& w, float h);

/// Throws vs::Error unless `map` is a whole shadow map of the scene's light type.
void checkShadowMap(const scene::Scene& scene, const ShadowMapView& map);

/// Rectifies row `row` over the columns [0, s.size()): S into `s` and, unless `t` is empty
/// (or the light directional), T into `t` (RGBA per column); `light` is the scene's light
/// model (spot falloff and projector). Rows are independent: threads may fill different rows
/// at once.
void rectifyRow(const EpipolarSetup& setup, const ShadowMapView& map,
                const reference::LightModel& light, uint32_t row, std::span<float> s,
                std::span<float> t);

/// Rectifies S for every row and column; `textured` also fills T (spot lights: always).
RectifiedMap rectifyShadowMap(const scene::Scene& scene, const EpipolarSetup& setup,
                              const ShadowMapView& map, bool textured);

}  // namespace vs::minmax
