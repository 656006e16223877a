#pragma once
// Incremental integration as a render method: the GPU renders the shadow map and the camera's
// surface distances (read back as for the reference), the CPU integrates the in-scattering on
// the rectified map (engine/minmax/incremental_integration.hpp).

#include <cstdint>

#include "image/float_image.hpp"
#include "minmax/incremental_integration.hpp"
#include "render/reference_frame.hpp"

namespace vs::render {

/// The requested AOV. The method runs `runs` times (>= 1); `stats` (if given) receives the
/// last run's counts, and as its times (totalMs, setupMs, cpuMs, fallbackCpuMs) the medians
/// of the runs after the first when there are several (the first warms the caches, as a GPU
/// method's warm-up frame does).
FloatImage renderIncrementalFrame(const ReferenceInputs& inputs, uint32_t runs,
                                  minmax::IncrementalStats* stats = nullptr);

}  // namespace vs::render
