#pragma once
// The CPU emulation of the whole min-max method for one frame: the executable spec of the GPU
// passes. Setup and tables in double (the CPU's share on the GPU path too), everything per
// texel and per pixel in float, as the shaders do it.

#include <cstddef>
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "image/float_image.hpp"
#include "minmax/epipolar_setup.hpp"
#include "minmax/minmax_settings.hpp"
#include "minmax/minmax_tree_cpu.hpp"
#include "minmax/rectify_cpu.hpp"
#include "minmax/scattering_tables.hpp"
#include "minmax/traversal_cpu.hpp"
#include "reference/surface_distance.hpp"
#include "scene/scene.hpp"

namespace vs::minmax {

struct MinmaxStats {
    size_t pixels = 0;     ///< pixels shaded
    size_t boundHits = 0;  ///< traversals that reached maxIterations (finished by a march)
    size_t epipolePixels =
        0;                  ///< pixels ray-marched instead (rayMarched: epipole discs, short spans)
    uint32_t terms = 0;     ///< SVD terms used (0 for a directional light)
    double residual = 0.0;  ///< the tables' largest relative SVD residual
    size_t iterations = 0;  ///< traversal nodes visited, summed over the traversed pixels
};

/// Everything the per-pixel pass reads, built once per frame (passes 3-5 of algorithm.md 10).
struct MinmaxFrame {
    EpipolarSetup setup;
    std::optional<ScatteringTables> tables;  ///< point and spot lights
    RectifiedMap rectified;
    MinmaxTree tree;
    std::optional<TexturedPrefix> textured;  ///< spot lights (falloff, projector)
};

/// Spot lights always take the textured path (their falloff is a T); point lights the plain
/// one; directional lights need no tables.
MinmaxFrame prepareMinmaxFrame(const scene::Scene& scene, uint32_t width, uint32_t height,
                               const ShadowMapView& shadowMap, const MinmaxSettings& settings);

/// In-scattered radiance of one traversed camera ray (unit direction v, length d) by the
/// min-max method; the caller has checked it is outside the epipole discs. `result` (may be
/// null) receives the traversal's counts.
glm::vec3 minmaxPixel(const scene::Scene& scene, const MinmaxFrame& frame,
                      const MinmaxSettings& settings, const glm::vec3& v, float d,
                      TraversalResult* result);

/// Whether the pixel with unit ray v is ray-marched instead of traversed: within
/// epipoleAngle of the epipole or the anti-epipole, or with a far-plane end coordinate below
/// minRaySpan * columnMax, or (point and spot lights) with a far-plane end closer to pi - beta
/// than tailThreshold. `farDistance` = camera zfar / dot(v, forward).
bool rayMarched(const MinmaxFrame& frame, const MinmaxSettings& settings, const glm::vec3& v,
                float farDistance);
/// The same from the setup and the tables alone (null for a directional light).
bool rayMarched(const EpipolarSetup& setup, const ScatteringTables* tables,
                const MinmaxSettings& settings, const glm::vec3& v, float farDistance);

/// The scatter image (R, G, B) of the min-max method. Ray-marched pixels are integrated by
/// the reference integrator against the same shadow map (fallback_march.hpp).
FloatImage renderMinmaxCpu(const scene::Scene& scene, uint32_t width, uint32_t height,
                           const reference::SurfaceDistance& distances,
                           const ShadowMapView& shadowMap, const MinmaxSettings& settings,
                           MinmaxStats* stats = nullptr);

}  // namespace vs::minmax
