// Loads the committed good scenes (tests/data/scenes, made by make_scenes.py) and checks the
// camera, light, medium and geometry against values worked out by hand below.

#include <cmath>
#include <cstring>
#include <span>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene/gltf_loader.hpp"
#include "scene_test_support.hpp"

namespace vs::scene {
namespace {

using test::scenesDir;
using ::testing::HasSubstr;

constexpr double kTol = 1e-6;

#define EXPECT_VEC3_NEAR(actual, ex, ey, ez)      \
    do {                                          \
        const glm::dvec3 a_ = glm::dvec3(actual); \
        EXPECT_NEAR(a_.x, (ex), kTol) << #actual; \
        EXPECT_NEAR(a_.y, (ey), kTol) << #actual; \
        EXPECT_NEAR(a_.z, (ez), kTol) << #actual; \
    } while (false)

float srgb(double code) {
    const double c = code / 255.0;
    return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

// point_hierarchy.gltf: root = T(1,2,3) * Ry(90 deg) * S(2). Ry(90) maps +X to -Z and +Z to +X,
// so a child point p lands at (1,2,3) + Ry(2p) with Ry(x,y,z) = (z, y, -x).
//   camera  T(0,0,5):                (1,2,3) + Ry(0,0,10)  = (11, 2, 3), looking Ry(0,0,-1) = -X
//   light   M(0,1,0) * T(0,0,1):     (1,2,3) + Ry(0,2,2)   = (3, 4, 3), I0 = 10 * (1,.5,.25)
//   floor   T(0,-1,0), vertex (-1,0,-1): (1,2,3) + Ry(-2,-2,-2) = (-1, 0, 5)
//   mirrored triangle T(5,0,0) * S(-1,1,1): (0,0,0),(1,0,0),(0,1,0) -> (5,0,0),(4,0,0),(5,1,0),
//   winding reversed (det < 0) to (5,0,0),(5,1,0),(4,0,0), whose flat normal is +Z.
void expectPointHierarchy(const Scene& s) {
    EXPECT_VEC3_NEAR(s.camera.position, 11, 2, 3);
    EXPECT_VEC3_NEAR(s.camera.forward, -1, 0, 0);
    EXPECT_VEC3_NEAR(s.camera.up, 0, 1, 0);
    EXPECT_DOUBLE_EQ(s.camera.yfov, 0.8);
    EXPECT_DOUBLE_EQ(s.camera.znear, 0.1);
    EXPECT_DOUBLE_EQ(s.camera.zfar, 50.0);

    EXPECT_EQ(s.light.type, LightType::Point);
    EXPECT_VEC3_NEAR(s.light.position, 3, 4, 3);
    EXPECT_VEC3_NEAR(s.light.intensity, 10, 5, 2.5);
    EXPECT_FALSE(s.light.texture);

    ASSERT_TRUE(s.medium);
    EXPECT_VEC3_NEAR(s.medium->sigmaS, 0.1, 0.2, 0.3);
    EXPECT_VEC3_NEAR(s.medium->sigmaA, 0.01, 0.02, 0.03);
    EXPECT_DOUBLE_EQ(s.medium->g, 0.3);

    ASSERT_EQ(s.materials.size(), 2u);  // the file's one, then the default for the triangle
    EXPECT_FLOAT_EQ(s.materials[0].baseColor.r, 0.8f);
    EXPECT_FLOAT_EQ(s.materials[0].baseColor.g, 0.6f);
    EXPECT_FLOAT_EQ(s.materials[0].baseColor.b, 0.4f);
    EXPECT_EQ(s.materials[1].baseColor, glm::vec4(1.0f));
    EXPECT_FALSE(s.materials[1].baseColorTexture);

    ASSERT_EQ(s.draws.size(), 2u);
    EXPECT_EQ(s.draws[0].firstIndex, 0u);
    EXPECT_EQ(s.draws[0].indexCount, 6u);
    EXPECT_EQ(s.draws[0].material, 0u);
    EXPECT_EQ(s.draws[1].firstIndex, 6u);
    EXPECT_EQ(s.draws[1].indexCount, 3u);
    EXPECT_EQ(s.draws[1].material, 1u);

    ASSERT_EQ(s.vertices.size(), 7u);
    EXPECT_VEC3_NEAR(s.vertices[0].position, -1, 0, 5);
    EXPECT_VEC3_NEAR(s.vertices[0].normal, 0, 1, 0);
    EXPECT_EQ(s.vertices[2].uv, glm::vec2(1.0f, 1.0f));
    ASSERT_EQ(s.indices.size(), 9u);
    EXPECT_VEC3_NEAR(s.vertices[s.indices[6]].position, 5, 0, 0);
    EXPECT_VEC3_NEAR(s.vertices[s.indices[7]].position, 5, 1, 0);
    EXPECT_VEC3_NEAR(s.vertices[s.indices[8]].position, 4, 0, 0);
    EXPECT_VEC3_NEAR(s.vertices[s.indices[6]].normal, 0, 0, 1);

    EXPECT_FALSE(s.bounds.empty);
    EXPECT_VEC3_NEAR(s.bounds.min, -1, 0, 0);
    EXPECT_VEC3_NEAR(s.bounds.max, 5, 1, 5);
}

TEST(SceneLoader, PointLightHierarchyGivesWorldTransforms) {
    const Scene s = loadScene(scenesDir() / "point_hierarchy.gltf");
    EXPECT_THAT(s.source, HasSubstr("point_hierarchy.gltf"));
    expectPointHierarchy(s);
}

TEST(SceneLoader, WindingMatchesNormalsEverywhere) {
    // Every triangle's geometric normal (from its world positions, counter-clockwise) must
    // agree with its vertex normals, including the mirrored instance.
    const Scene s = loadScene(scenesDir() / "point_hierarchy.gltf");
    for (std::size_t t = 0; t < s.indices.size(); t += 3) {
        const auto& a = s.vertices[s.indices[t]];
        const auto& b = s.vertices[s.indices[t + 1]];
        const auto& c = s.vertices[s.indices[t + 2]];
        const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
        EXPECT_GT(glm::dot(n, a.normal), 0.0f) << "triangle " << t / 3;
    }
}

TEST(SceneLoader, GlbMatchesGltf) {
    const Scene glb = loadScene(scenesDir() / "point_hierarchy.glb");
    expectPointHierarchy(glb);
    const Scene gltf = loadScene(scenesDir() / "point_hierarchy.gltf");
    ASSERT_EQ(glb.vertices.size(), gltf.vertices.size());
    for (std::size_t i = 0; i < glb.vertices.size(); ++i) {
        EXPECT_EQ(glb.vertices[i].position, gltf.vertices[i].position);
        EXPECT_EQ(glb.vertices[i].normal, gltf.vertices[i].normal);
        EXPECT_EQ(glb.vertices[i].uv, gltf.vertices[i].uv);
    }
    EXPECT_EQ(glb.indices, gltf.indices);
}

TEST(SceneLoader, GlbWrittenInTheTestLoads) {
    // The .gltf's own document, with its data-URI buffer moved into a BIN chunk.
    test::Json doc = test::readJson(scenesDir() / "point_hierarchy.gltf");
    const std::string uri = doc["buffers"][0]["uri"];
    const std::string bin = test::unbase64(uri.substr(uri.find(',') + 1));
    ASSERT_EQ(bin.size(), doc["buffers"][0]["byteLength"].get<std::size_t>());
    doc["buffers"][0].erase("uri");
    test::TempDir dir;
    const auto file = dir.writeRaw("written.glb", test::makeGlb(doc, bin));
    const Scene s = loadScene(file);
    EXPECT_THAT(s.source, HasSubstr("written.glb"));
    expectPointHierarchy(s);
}

// spot_projector.gltf: spot at (0,4,0) rotated -90 deg about X, so -Z -> -Y and +Y -> -Z. The
// projector and the floor's base colour share tiny_2x2.png, so it is loaded once.
TEST(SceneLoader, SpotLightWithProjectorTexture) {
    const Scene s = loadScene(scenesDir() / "spot_projector.gltf");
    EXPECT_EQ(s.light.type, LightType::Spot);
    EXPECT_VEC3_NEAR(s.light.position, 0, 4, 0);
    EXPECT_VEC3_NEAR(s.light.direction, 0, -1, 0);
    EXPECT_VEC3_NEAR(s.light.up, 0, 0, -1);
    EXPECT_VEC3_NEAR(s.light.intensity, 20, 20, 20);
    EXPECT_DOUBLE_EQ(s.light.innerConeAngle, 0.2);
    EXPECT_DOUBLE_EQ(s.light.outerConeAngle, 0.5);
    EXPECT_FALSE(s.medium);

    EXPECT_VEC3_NEAR(s.camera.position, 0, 2, 6);
    EXPECT_VEC3_NEAR(s.camera.forward, 0, 0, -1);

    ASSERT_EQ(s.textures.size(), 1u);
    ASSERT_EQ(s.light.texture, 0u);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].baseColorTexture, 0u);

    const Texture& t = s.textures[0];
    EXPECT_EQ(t.name, "tiny");
    ASSERT_EQ(t.width, 2u);
    ASSERT_EQ(t.height, 2u);
    ASSERT_EQ(t.rgba.size(), 16u);
    // Row 0 is the top row: red, then green with alpha 128.
    EXPECT_FLOAT_EQ(t.rgba[0], 1.0f);
    EXPECT_FLOAT_EQ(t.rgba[1], 0.0f);
    EXPECT_FLOAT_EQ(t.rgba[3], 1.0f);
    EXPECT_FLOAT_EQ(t.rgba[5], 1.0f);
    EXPECT_FLOAT_EQ(t.rgba[7], 128.0f / 255.0f);  // alpha stays linear
    EXPECT_FLOAT_EQ(t.rgba[10], 1.0f);            // blue, bottom left
    EXPECT_NEAR(t.rgba[12], srgb(128), 1e-6);     // sRGB 128 -> about 0.2159 linear
    EXPECT_NEAR(t.rgba[12], 0.2158605, 1e-6);
}

// directional.gltf: sun rotated -60 deg about X: -Z -> (0, -sin 60, -cos 60). Camera rotated
// -0.3 rad about X. Floor scaled by 4, with uint8 indices, normalized uint16 uvs and no normals
// (so flat normals, one vertex per triangle corner).
TEST(SceneLoader, DirectionalLightAndFlatNormals) {
    const Scene s = loadScene(scenesDir() / "directional.gltf");
    EXPECT_EQ(s.light.type, LightType::Directional);
    EXPECT_VEC3_NEAR(s.light.direction, 0, -std::sqrt(0.75), -0.5);
    EXPECT_VEC3_NEAR(s.light.intensity, 3, 3, 3);

    EXPECT_VEC3_NEAR(s.camera.position, 0, 3, 8);
    EXPECT_VEC3_NEAR(s.camera.forward, 0, std::sin(-0.3), -std::cos(0.3));
    EXPECT_VEC3_NEAR(s.camera.up, 0, std::cos(0.3), std::sin(-0.3));

    ASSERT_TRUE(s.medium);
    EXPECT_VEC3_NEAR(s.medium->sigmaS, 0.05, 0.05, 0.05);
    EXPECT_VEC3_NEAR(s.medium->sigmaA, 0, 0, 0);
    EXPECT_EQ(s.medium->g, 0.0);

    ASSERT_EQ(s.vertices.size(), 6u);
    for (const Vertex& v : s.vertices) {
        EXPECT_VEC3_NEAR(v.normal, 0, 1, 0);
    }
    EXPECT_VEC3_NEAR(s.vertices[0].position, -4, 0, -4);
    EXPECT_VEC3_NEAR(s.vertices[1].position, 4, 0, 4);  // index 2
    EXPECT_EQ(s.vertices[1].uv, glm::vec2(1.0f, 1.0f));
    ASSERT_EQ(s.materials.size(), 1u);  // the default
    ASSERT_EQ(s.draws.size(), 1u);
    EXPECT_EQ(s.draws[0].indexCount, 6u);
}

TEST(SceneLoader, FromMemoryWithDataUris) {
    const std::string bytes = test::readBytes(scenesDir() / "point_hierarchy.gltf");
    const Scene s = loadSceneFromMemory(std::as_bytes(std::span(bytes)), "embedded", {});
    EXPECT_EQ(s.source, "embedded");
    expectPointHierarchy(s);
}

TEST(SceneLoader, FromMemoryRefusesExternalFilesWithoutBaseDir) {
    const std::string bytes = test::readBytes(scenesDir() / "spot_projector.gltf");
    try {
        (void)loadSceneFromMemory(std::as_bytes(std::span(bytes)), "embedded", {});
        FAIL() << "loaded";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("embedded: buffers[0].uri"));
        EXPECT_THAT(e.what(), HasSubstr("without a base directory"));
    }
}

TEST(SceneLoader, FromMemoryResolvesInsideBaseDir) {
    const std::string bytes = test::readBytes(scenesDir() / "spot_projector.gltf");
    const Scene s = loadSceneFromMemory(std::as_bytes(std::span(bytes)), "mem", scenesDir());
    EXPECT_EQ(s.textures.size(), 1u);
}

TEST(SceneLoader, CommittedBadScenesAreRefused) {
    struct Case {
        const char* file;
        std::vector<const char*> words;
    };
    const std::vector<Case> cases = {
        {"bad_node_cycle.gltf", {"nodes[", "cycle"}},
        {"bad_no_zfar.gltf", {"cameras[0].perspective.zfar", "finite far plane"}},
        {"bad_uri_escape.gltf", {"buffers[0].uri", "\"..\""}},
        {"bad_truncated.glb", {"glb header", "truncated"}},
    };
    for (const Case& c : cases) {
        const std::string message = test::loadError(scenesDir() / c.file);
        EXPECT_THAT(message, HasSubstr(c.file));
        for (const char* word : c.words) {
            EXPECT_THAT(message, HasSubstr(word)) << c.file;
        }
    }
}

}  // namespace
}  // namespace vs::scene
