#pragma once
// One slice of incremental integration (incremental_integration.hpp): its camera rays in
// increasing beta, the columns they read turning from lit to shadowed as beta passes S.

#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "minmax/epipolar_setup.hpp"
#include "minmax/rectify_cpu.hpp"
#include "minmax/scattering_tables.hpp"
#include "reference/light_model.hpp"
#include "scene/scene.hpp"

namespace vs::minmax {

/// A traversed camera ray of the slice, in the float arithmetic of pixelCoordinates.
struct SliceRay {
    uint32_t pixel = 0;  ///< y * width + x
    float beta = 0.0f;
    float sinBeta = 0.0f;
    float cosBeta = 1.0f;
    float xEnd = 0.0f;  ///< columnMap.coordinate(end), not clamped
};

/// What every slice of a frame reads.
struct SliceFrame {
    const scene::Scene& scene;
    const EpipolarSetup& setup;
    const ScatteringTables* tables;  ///< null for a directional light
    const ShadowMapView& shadowMap;
    const reference::LightModel& light;
};

struct SliceCounts {
    size_t columns = 0;   ///< columns rectified and put in the tree (or the runs)
    size_t removals = 0;  ///< of them, turned shadowed by the slice's last ray
};

/// image[3 pixel + c] = value[c] for c = R, G, B.
void storeRgb(std::span<float> image, size_t pixel, const glm::vec3& value);

/// Rectifies row `row` over the columns the rays read (up to the largest c_end), sorts `rays`
/// by (beta, pixel), and writes each ray's in-scattered radiance (R, G, B) to
/// scatter[3 ray.pixel ..]; no other pixel is touched.
SliceCounts integrateSlice(const SliceFrame& frame, uint32_t row, std::span<SliceRay> rays,
                           std::span<float> scatter);

}  // namespace vs::minmax
