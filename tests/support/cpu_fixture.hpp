#pragma once
// The CPU methods' test bench (min-max emulation, incremental integration): a scene built in
// code with its traced shadow map, exact surfaces and CPU reference image, made once per name
// and process.

#include <cstdint>
#include <string>
#include <vector>

#include "image/float_image.hpp"
#include "minmax/rectify_cpu.hpp"
#include "reference/surface_distance.hpp"
#include "scene/light_projection.hpp"
#include "scene/scene.hpp"

namespace vs::test {

inline constexpr uint32_t kCpuFixtureWidth = 96;
inline constexpr uint32_t kCpuFixtureHeight = 72;
inline constexpr uint32_t kCpuFixtureShadowSize = 256;

struct CpuFixture {
    scene::Scene scene;
    scene::LightProjection projection;
    std::vector<float> texels;  ///< the shadow map, traced against the triangles
    reference::SurfaceDistance surfaces;
    /// The reference scatter image on the same shadow map (relative tolerance 1e-5).
    FloatImage reference;

    minmax::ShadowMapView map() const { return {&projection, kCpuFixtureShadowSize, texels}; }
};

/// "point", "spot", "directional" (occluderScene), "point facing", "spot facing",
/// "directional facing" (facingScene; the directional light tilted), "empty", and
/// "grate <type>" with an optional " facing" or " away" (grateScene). Throws on other names.
scene::Scene namedTestScene(const std::string& name);

/// The fixture of namedTestScene(name) at kCpuFixtureWidth x kCpuFixtureHeight, cached.
const CpuFixture& cpuFixture(const std::string& name);

/// sum |a - r| / sum |r| over every sample (compareImages; +inf for a NaN or infinity).
double relativeL1(const FloatImage& a, const FloatImage& r);

}  // namespace vs::test
