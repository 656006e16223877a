// Which host layers the point light's resample draws for each of volshadow's faces
// (passes/host_io/host_shadow_coverage.hpp): never one fewer than the texels need, checked
// texel by texel as the shader chooses (the first layer whose frustum holds the texel's
// ray, in float), and one layer a face when the host's layers are volshadow's faces.

#include <gtest/gtest.h>

#include <bit>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "passes/host_io/host_shadow_coverage.hpp"

namespace {

using vs::passes::HostShadowParams;

constexpr uint32_t kSize = 48;

// Six 90-degree frusta from `origin`, turned by `turn` (a host's own face orientation).
HostShadowParams hostLayers(const glm::dvec3& origin, const glm::dmat3& turn) {
    HostShadowParams p{};
    const glm::dmat4 projection = glm::perspective(glm::radians(90.0), 1.0, 0.05, 50.0);
    for (size_t k = 0; k < 6; ++k) {
        const vs::scene::CubeFaceAxes& f = vs::scene::kCubeFaces[k];
        const glm::dvec3 forward = turn * f.m;
        const glm::dvec3 up = turn * -f.t;
        p.viewProjection[k] = glm::mat4(projection * glm::lookAt(origin, origin + forward, up));
    }
    return p;
}

// The layer the shader keeps for texel (i, j) of `face`: the first whose frustum holds the
// texel's ray, in float as the shader tests it; none when no layer does.
std::optional<uint32_t> firstLayer(const HostShadowParams& p, const vs::scene::CubeFaceAxes& face,
                                   const glm::vec3& origin, uint32_t i, uint32_t j) {
    const glm::vec2 st = 2.0f * (glm::vec2(float(i), float(j)) + 0.5f) / float(kSize) - 1.0f;
    const glm::vec3 onRay = origin + glm::normalize(glm::vec3(face.m) + st.x * glm::vec3(face.s) +
                                                    st.y * glm::vec3(face.t));
    for (uint32_t k = 0; k < 6; ++k) {
        const glm::vec4 clip = p.viewProjection[k] * glm::vec4(onRay, 1.0f);
        if (clip.w <= 0.0f) {
            continue;
        }
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        if (std::abs(ndc.x) > 1.0f || std::abs(ndc.y) > 1.0f) {
            continue;
        }
        return k;
    }
    return std::nullopt;
}

// Every texel's layer is drawn; returns the draws (layers over all faces).
int checkEveryTexel(const HostShadowParams& p, const glm::dvec3& origin) {
    const std::array<uint32_t, 6> masks = vs::passes::hostLayersOfEachFace(p, 6, origin, kSize);
    int draws = 0;
    for (size_t f = 0; f < 6; ++f) {
        draws += std::popcount(masks[f]);
        for (uint32_t j = 0; j < kSize; ++j) {
            for (uint32_t i = 0; i < kSize; ++i) {
                const std::optional<uint32_t> k =
                    firstLayer(p, vs::scene::kCubeFaces[f], glm::vec3(origin), i, j);
                if (k) {
                    EXPECT_NE(masks[f] & (1u << *k), 0u)
                        << "face " << f << " texel " << i << "," << j << " needs layer " << *k;
                }
            }
        }
    }
    return draws;
}

TEST(HostShadowCoverage, AHostWithVolshadowsFacesDrawsEachFaceOnce) {
    const glm::dvec3 origin(1.0, 2.5, -3.0);
    const HostShadowParams p = hostLayers(origin, glm::dmat3(1.0));
    const std::array<uint32_t, 6> masks = vs::passes::hostLayersOfEachFace(p, 6, origin, kSize);
    for (uint32_t f = 0; f < 6; ++f) {
        EXPECT_EQ(masks[f], 1u << f) << "face " << f;
    }
    EXPECT_EQ(checkEveryTexel(p, origin), 6);
}

TEST(HostShadowCoverage, TurnedHostLayersAreAllDrawnWhereTheyHoldATexel) {
    const glm::dvec3 origin(0.0, 1.0, 0.0);
    for (const glm::dvec3& axis : {glm::dvec3(0, 1, 0), glm::dvec3(1, 1, 0), glm::dvec3(1, 2, 3)}) {
        for (double degrees : {10.0, 45.0, 73.0}) {
            SCOPED_TRACE(testing::Message() << degrees << " degrees about " << axis.x << ","
                                            << axis.y << "," << axis.z);
            const glm::dmat3 turn(
                glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis)));
            const int draws = checkEveryTexel(hostLayers(origin, turn), origin);
            EXPECT_LT(draws, 36);  // measured: 18 to 26 of 36
        }
    }
}

// A host that rendered from a point a little off the light: the bound still keeps every
// layer a texel needs.
TEST(HostShadowCoverage, AnApexOffTheLightIsStillCovered) {
    const glm::dvec3 light(0.0, 1.0, 0.0);
    const glm::dmat3 turn(glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::dvec3(0, 1, 0)));
    EXPECT_LE(checkEveryTexel(hostLayers(light + glm::dvec3(0.01, -0.02, 0.005), turn), light), 36);
}

}  // namespace
