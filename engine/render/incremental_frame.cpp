#include "render/incremental_frame.hpp"

#include <algorithm>
#include <vector>

#include "core/error.hpp"
#include "scene/light_projection.hpp"

namespace vs::render {

namespace {

/// Side of the stand-in map of a scene without geometry.
constexpr uint32_t kUnshadowedMapSize = 16;

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

}  // namespace

FloatImage renderIncrementalFrame(const ReferenceInputs& in, uint32_t runs,
                                  minmax::IncrementalStats* stats) {
    if (runs == 0) {
        fail("renderIncrementalFrame: 0 runs");
    }
    const reference::SurfaceDistance surfaces = readBackSurfaces(in);
    // Without geometry there is no shadow map: a map in which nothing occludes stands in.
    std::vector<float> unshadowed;
    minmax::ShadowMapView map{&in.projection, in.settings.shadowSize, in.shadowMap};
    if (in.shadowMap.empty()) {
        unshadowed.assign(size_t{in.projection.faces} * kUnshadowedMapSize * kUnshadowedMapSize,
                          scene::kNoOccluder);
        map = {&in.projection, kUnshadowedMapSize, unshadowed};
    }
    minmax::IncrementalImages images;
    minmax::IncrementalStats last;
    std::vector<double> totalMs, setupMs, cpuMs, fallbackCpuMs;
    for (uint32_t run = 0; run < runs; ++run) {
        images =
            minmax::renderIncrementalCpu(in.scene, in.settings.width, in.settings.height, surfaces,
                                         map, in.settings.minmax, in.settings.threads, &last);
        if (runs == 1 || run > 0) {
            totalMs.push_back(last.totalMs);
            setupMs.push_back(last.setupMs);
            cpuMs.push_back(last.cpuMs);
            fallbackCpuMs.push_back(last.fallbackCpuMs);
        }
    }
    last.totalMs = median(totalMs);
    last.setupMs = median(setupMs);
    last.cpuMs = median(cpuMs);
    last.fallbackCpuMs = median(fallbackCpuMs);
    if (stats) {
        *stats = last;
    }
    return composeAov(in, std::move(images.scatter), std::move(images.transmittance));
}

}  // namespace vs::render
