// The shadow map the GPU renders must be the one the CPU thinks it is: for spot, point (cube)
// and directional lights, points just in front of the occluder are lit and points just
// behind it are shadowed according to scene::litByShadowMap on the read-back texels, and the
// stored distances match the geometry.

#include <cmath>

#include "fg/vulkan_backend.hpp"
#include "gpu/gpu_fixture.hpp"
#include "passes/gpu_scene.hpp"
#include "passes/shadow_map/shadow_map_pass.hpp"
#include "scene/light_projection.hpp"
#include "support/test_scenes.hpp"
#include "vk/pipeline_library.hpp"

namespace volshadow {
// gtest prints the parameter by its name, found next to the type (scene::LightType is the
// public volshadow::LightType).
void PrintTo(LightType type, std::ostream* os) {
    *os << toString(type);
}
}  // namespace volshadow

namespace vs::test {
namespace {

class ShadowMap : public GpuTest, public ::testing::WithParamInterface<scene::LightType> {};

std::vector<float> renderShadowMap(vk::Context& context, const scene::Scene& s,
                                   const scene::LightProjection& projection, uint32_t size) {
    passes::GpuScene gpu(context, s);
    vk::PipelineLibrary pipelines(context);
    vk::Sampler nearest(context, false);
    vk::Sampler linear(context, true);
    vk::Buffer unused(context, 256, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    const passes::PassResources resources{.pipelines = pipelines,
                                          .nearest = nearest.handle(),
                                          .linear = linear.handle(),
                                          .frameUniforms = unused.handle(),
                                          .frameUniformBytes = 256,
                                          .scene = s,
                                          .shadowed = s.hasGeometry(),
                                          .geometry = &gpu};
    vk::Image map(context, passes::shadowMapDesc(projection, size),
                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                      VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    fg::FrameGraph graph;
    const fg::ImageHandle target = graph.importImage("shadow-map", map.physical(),
                                                     fg::access::kNone, fg::access::kTransferSrc);
    (void)passes::addShadowMapPasses(graph, resources, projection, size, target);
    graph.compile();
    fg::TransientPool pool(context);
    const std::vector<vk::PassTime> times = fg::runGraph(context, graph, pool);
    EXPECT_EQ(times.size(), projection.faces);
    std::vector<float> texels;
    for (uint32_t face = 0; face < projection.faces; ++face) {
        const std::vector<float> f =
            vk::readbackFloats(context, map, fg::access::kTransferSrc, 0, face);
        texels.insert(texels.end(), f.begin(), f.end());
    }
    return texels;
}

TEST_P(ShadowMap, CpuLookupAgreesWithTheRenderedMap) {
    const scene::Scene s = occluderScene(GetParam(), 1.0);
    const scene::LightProjection projection = scene::makeLightProjection(s);
    constexpr uint32_t kSize = 128;
    const std::vector<float> texels = renderShadowMap(context(), s, projection, kSize);
    for (float t : texels) {
        ASSERT_TRUE(std::isfinite(t));
    }
    // Points above the square (towards the light) are lit, below it are shadowed; points
    // beside it (outside its shadow) are lit. Stay clear of the square's edges by a few texels.
    int checked = 0;
    for (double x = -0.35; x <= 0.35; x += 0.1) {
        for (double y = -0.35; y <= 0.35; y += 0.1) {
            EXPECT_TRUE(scene::litByShadowMap(projection, kSize, texels, {x, y, 0.2}))
                << "above the occluder at " << x << "," << y;
            EXPECT_FALSE(scene::litByShadowMap(projection, kSize, texels, {x * 0.5, y * 0.5, -0.5}))
                << "in its shadow at " << x * 0.5 << "," << y * 0.5;
            ++checked;
        }
    }
    EXPECT_TRUE(scene::litByShadowMap(projection, kSize, texels, {0.0, 0.0, 2.0}));
    EXPECT_GT(checked, 40);

    // The texel under the light's axis stores the distance to the square's centre.
    const scene::ShadowLookup centre = projectToShadowMap(projection, kSize, {0.0, 0.0, 0.0});
    ASSERT_TRUE(centre.valid);
    const size_t index =
        (size_t(centre.face) * kSize + size_t(centre.texel.y)) * kSize + size_t(centre.texel.x);
    EXPECT_NEAR(texels[index], centre.distance, 1e-3 * projection.depthRange);
}

TEST_P(ShadowMap, EmptyTexelsHoldTheNoOccluderValue) {
    const scene::Scene s = occluderScene(GetParam(), 0.2);
    const scene::LightProjection projection = scene::makeLightProjection(s);
    const std::vector<float> texels = renderShadowMap(context(), s, projection, 64);
    size_t empty = 0;
    for (float t : texels) {
        empty += t == scene::kNoOccluder ? 1 : 0;
    }
    // A directional map is fitted to the scene bounds, so there the square fills half of it.
    EXPECT_GT(empty, texels.size() / 4);
    EXPECT_LT(empty, texels.size());
}

INSTANTIATE_TEST_SUITE_P(Lights, ShadowMap,
                         ::testing::Values(scene::LightType::Spot, scene::LightType::Point,
                                           scene::LightType::Directional),
                         [](const auto& p) { return std::string(scene::toString(p.param)); });

}  // namespace
}  // namespace vs::test
