#include "support/cpu_fixture.hpp"

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <utility>

#include "core/error.hpp"
#include "image/compare.hpp"
#include "reference/cpu_shadow_map.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/triangle_bvh.hpp"
#include "reference/visibility.hpp"
#include "support/test_scenes.hpp"

namespace vs::test {

scene::Scene namedTestScene(const std::string& name) {
    using scene::LightType;
    const std::pair<const char*, LightType> types[] = {{"point", LightType::Point},
                                                       {"spot", LightType::Spot},
                                                       {"directional", LightType::Directional}};
    for (const auto& [typeName, type] : types) {
        const std::string grate = std::string("grate ") + typeName;
        if (name == grate) {
            return grateScene(type, GrateView::Across);
        }
        if (name == grate + " facing") {
            return grateScene(type, GrateView::Facing);
        }
        if (name == grate + " away") {
            return grateScene(type, GrateView::Away);
        }
        if (name == typeName) {
            return occluderScene(type);
        }
    }
    if (name == "empty") {
        return emptyScene();
    }
    if (name == "point facing") {
        return facingScene(LightType::Point);
    }
    if (name == "spot facing") {
        return facingScene(LightType::Spot);
    }
    if (name == "directional facing") {
        scene::Scene s = facingScene(LightType::Directional);
        s.light.direction = glm::normalize(glm::dvec3(-0.3, 0.1, -1.0));
        return s;
    }
    fail("namedTestScene: no test scene called '{}'", name);
}

const CpuFixture& cpuFixture(const std::string& name) {
    static std::map<std::string, std::unique_ptr<CpuFixture>> cache;
    auto& slot = cache[name];
    if (slot) {
        return *slot;
    }
    slot = std::make_unique<CpuFixture>();
    CpuFixture& f = *slot;
    f.scene = namedTestScene(name);
    f.projection = scene::makeLightProjection(f.scene);
    const auto bvh =
        std::make_shared<const reference::TriangleBvh>(reference::TriangleBvh::fromScene(f.scene));
    f.texels = reference::traceShadowMap(f.projection, kCpuFixtureShadowSize, *bvh);
    f.surfaces = f.scene.hasGeometry() ? reference::surfacesFromGeometry(bvh, f.scene.camera)
                                       : reference::noSurfaces();
    const reference::ShadowMapVisibility visibility(f.projection, kCpuFixtureShadowSize, f.texels);
    reference::IntegratorOptions options;
    options.relativeTolerance = 1e-5;
    options.minVisibilitySamples = 2048;
    const auto t0 = std::chrono::steady_clock::now();
    f.reference = reference::renderReference(f.scene, kCpuFixtureWidth, kCpuFixtureHeight,
                                             f.surfaces, visibility, options)
                      .scatter;
    std::printf("[%s] reference %.2f s\n", name.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return f;
}

double relativeL1(const FloatImage& a, const FloatImage& r) {
    return compareImages(a, r).relativeL1;
}

}  // namespace vs::test
