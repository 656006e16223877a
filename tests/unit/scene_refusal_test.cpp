// One test per kind of refusal: each takes a good scene (a committed one, or one built with
// the geometry it needs), breaks one thing, writes it to a temporary folder and checks that
// loading throws vs::Error whose message starts with the file, names the field and says what
// is wrong.

#include <functional>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene/gltf_loader.hpp"
#include "scene_test_support.hpp"

namespace vs::scene {
namespace {

using test::Json;
using test::TempDir;
namespace fs = std::filesystem;

struct RefusalCase {
    std::string name;
    std::function<fs::path(const TempDir&)> make;  // writes the broken scene, returns its path
    std::vector<std::string> words;                // field and problem, all must appear
    LoadLimits limits{};
};

Json pointScene() {
    return test::readJson(test::scenesDir() / "point_hierarchy.gltf");
}

/// The spot scene, with its .bin and .png copied next to where the test writes it.
Json spotScene(const TempDir& dir, bool copyBin = true) {
    for (const char* file : {"spot_projector.bin", "tiny_2x2.png"}) {
        if (copyBin || std::string(file) != "spot_projector.bin") {
            fs::copy_file(test::scenesDir() / file, dir.path() / file,
                          fs::copy_options::overwrite_existing);
        }
    }
    return test::readJson(test::scenesDir() / "spot_projector.gltf");
}

/// A case that edits the point scene.
RefusalCase point(std::string name, std::function<void(Json&)> edit, std::vector<std::string> words,
                  LoadLimits limits = {}) {
    return {name,
            [edit, name](const TempDir& dir) {
                Json doc = pointScene();
                edit(doc);
                return dir.write(name + ".gltf", doc);
            },
            std::move(words), limits};
}

/// A case that edits the spot scene (external .bin and .png).
RefusalCase spot(std::string name, std::function<void(Json&)> edit, std::vector<std::string> words,
                 LoadLimits limits = {}) {
    return {name,
            [edit, name](const TempDir& dir) {
                Json doc = spotScene(dir);
                edit(doc);
                return dir.write(name + ".gltf", doc);
            },
            std::move(words), limits};
}

/// A case built from chosen geometry.
RefusalCase geometry(std::string name, test::Geometry g, std::vector<std::string> words) {
    return {name,
            [g, name](const TempDir& dir) {
                return dir.write(name + ".gltf", test::sceneWithGeometry(g));
            },
            std::move(words)};
}

/// A case whose file text is written as given (for what JSON editing cannot express).
RefusalCase raw(std::string name, std::function<std::string()> text, std::vector<std::string> words,
                LoadLimits limits = {}) {
    return {name, [text, name](const TempDir& dir) { return dir.writeRaw(name + ".gltf", text()); },
            std::move(words), limits};
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

Json& medium(Json& doc) {
    return doc["extensions"]["VOLSHADOW_medium"];
}
Json& pointLight(Json& doc) {
    return doc["extensions"]["KHR_lights_punctual"]["lights"][0];
}
Json& perspective(Json& doc) {
    return doc["cameras"][0]["perspective"];
}
Json& primitive(Json& doc) {
    return doc["meshes"][0]["primitives"][0];
}

std::vector<RefusalCase> cases() {
    std::vector<RefusalCase> c;

    // --- Files, JSON and containers ---
    c.push_back({"MissingFile",
                 [](const TempDir& dir) { return dir.path() / "absent.gltf"; },
                 {"cannot open", "no such file"}});
    c.push_back(raw("MalformedJson",
                    [] { return std::string(R"({"asset": {"version": "2.0"}, "nodes": [1,)"); },
                    {"malformed JSON at nodes[1]", "parse error"}));
    c.push_back(raw("InfInTranslation",
                    [] {
                        return replaced(pointScene().dump(), R"("translation":[1.0,2.0,3.0])",
                                        R"("translation":[1e400,2.0,3.0])");
                    },
                    {"malformed JSON at nodes[0].translation[0]", "number overflow"}));
    c.push_back(raw("DeepNesting",
                    [] {
                        return R"({"asset": {"version": "2.0"}, "extras": )" +
                               std::string(100, '[') + std::string(100, ']') + "}";
                    },
                    {"JSON at extras[0][0]", "nesting deeper than 64"}));
    c.push_back(raw(
        "TooManyJsonValues", [] { return pointScene().dump(); },
        {"JSON at ", "more than 50 JSON values", "LoadLimits::maxJsonValues"},
        LoadLimits{.maxJsonValues = 50}));
    c.push_back(point("AssetVersion1", [](Json& d) { d["asset"]["version"] = "1.0"; },
                      {"asset.version", "only glTF 2.x"}));
    c.push_back(point("RequiredExtensionUnsupported",
                      [](Json& d) { d["extensionsRequired"] = {"KHR_draco_mesh_compression"}; },
                      {"extensionsRequired[0]", "KHR_draco_mesh_compression", "not supported"}));
    c.push_back(point(
        "FileAboveCap", [](Json&) {}, {"bytes, above the limit", "maxFileBytes"},
        LoadLimits{.maxFileBytes = 1000}));
    c.push_back({"GlbBadVersion",
                 [](const TempDir& dir) {
                     std::string bytes = test::readBytes(test::scenesDir() / "point_hierarchy.glb");
                     bytes[4] = 1;
                     return dir.writeRaw("GlbBadVersion.glb", bytes);
                 },
                 {"glb header", "version 1"}});
    c.push_back({"GlbTruncated",
                 [](const TempDir& dir) {
                     const std::string bytes =
                         test::readBytes(test::scenesDir() / "point_hierarchy.glb");
                     return dir.writeRaw("GlbTruncated.glb", bytes.substr(0, bytes.size() - 8));
                 },
                 {"glb header", "length", "truncated"}});
    c.push_back({"GlbBinShorterThanBuffer",
                 [](const TempDir& dir) {
                     Json doc = pointScene();
                     doc["buffers"][0].erase("uri");
                     return dir.writeRaw("GlbBinShorterThanBuffer.glb",
                                         test::makeGlb(doc, std::string(100, '\0')));
                 },
                 {"buffers[0].byteLength", "BIN chunk holds only 100 bytes"}});

    // --- Buffers, views and accessors ---
    c.push_back(point("BufferLongerThanDataUri",
                      [](Json& d) { d["buffers"][0]["byteLength"] = 184; },
                      {"buffers[0].byteLength = 184", "its data: URI holds 176 bytes"}));
    c.push_back({"ExternalBufferTruncated",
                 [](const TempDir& dir) {
                     const Json doc = spotScene(dir);
                     const std::string bin = test::readBytes(dir.path() / "spot_projector.bin");
                     dir.writeRaw("spot_projector.bin", bin.substr(0, 100));
                     return dir.write("ExternalBufferTruncated.gltf", doc);
                 },
                 {"buffers[0].byteLength = 140", "\"spot_projector.bin\" holds 100 bytes"}});
    c.push_back({"ExternalBufferMissing",
                 [](const TempDir& dir) {
                     return dir.write("ExternalBufferMissing.gltf", spotScene(dir, false));
                 },
                 {"buffers[0].uri = \"spot_projector.bin\"", "file not found"}});
    c.push_back(point("BufferViewOutOfBuffer",
                      [](Json& d) { d["bufferViews"][0]["byteOffset"] = 170; },
                      {"bufferViews[0]", "runs past the end of buffers[0]"}));
    c.push_back(point("BufferViewBufferOutOfRange",
                      [](Json& d) { d["bufferViews"][0]["buffer"] = 3; },
                      {"bufferViews[0].buffer = 3", "out of range"}));
    c.push_back(point("AccessorBeyondView", [](Json& d) { d["accessors"][0]["count"] = 5; },
                      {"accessors[0].count = 5", "runs past bufferViews[0].byteLength 48"}));
    c.push_back(point("AccessorOffsetBeyondView",
                      [](Json& d) { d["accessors"][0]["byteOffset"] = 40; },
                      {"accessors[0].count = 4", "byteOffset 40", "runs past"}));
    c.push_back(point("AccessorHugeCount",
                      [](Json& d) { d["accessors"][0]["count"] = uint64_t{1} << 62; },
                      {"accessors[0].count", "runs past bufferViews[0]"}));
    c.push_back(point("AccessorWrongComponentType",
                      [](Json& d) { d["accessors"][0]["componentType"] = 5123; },
                      {"accessors[0] (POSITION", "cannot be used as POSITION"}));
    c.push_back(geometry("IndexOutOfRange", {.indices = {0, 1, 7}},
                         {"accessors[1] (indices of meshes[0].primitives[0])", "element 2 = 7",
                          "out of range of the 3 vertices"}));
    c.push_back(geometry("IndicesNotTriangles", {.indices = {0, 1}},
                         {"meshes[0].primitives[0]", "not a whole number of triangles"}));
    c.push_back(geometry("NanPosition", {.positions = {0, 0, 0, kNaN, 0, 0, 0, 1, 0}},
                         {"accessors[0] (POSITION", "element 1 is not finite"}));
    c.push_back(geometry("InfPosition", {.positions = {0, 0, 0, 1, 0, 0, 0, kInf, 0}},
                         {"accessors[0] (POSITION", "element 2 is not finite"}));
    c.push_back(geometry("NanNormal", {.normals = {0, 0, 1, 0, 0, 1, kNaN, 0, 1}},
                         {"accessors[1] (NORMAL", "element 2 is not finite"}));
    c.push_back(geometry("ZeroNormal", {.normals = {0, 0, 1, 0, 0, 0, 0, 0, 1}},
                         {"accessors[1] (NORMAL", "element 1 has zero length"}));
    c.push_back(geometry("NanUv", {.uvs = {0, 0, 1, kNaN, 0, 1}},
                         {"accessors[1] (TEXCOORD_0", "element 1 is not finite"}));
    c.push_back(geometry("AttributeCountMismatch", {.normals = {0, 0, 1, 0, 0, 1}},
                         {"attributes.NORMAL", "2 elements, but POSITION has 3"}));

    // --- Meshes and materials ---
    c.push_back(point("PrimitiveModeLines", [](Json& d) { primitive(d)["mode"] = 1; },
                      {"meshes[0].primitives[0].mode = 1 (LINES)", "only TRIANGLES"}));
    c.push_back(point("PositionMissing",
                      [](Json& d) { primitive(d)["attributes"].erase("POSITION"); },
                      {"meshes[0].primitives[0].attributes.POSITION", "missing"}));
    c.push_back(point("MaterialOutOfRange", [](Json& d) { primitive(d)["material"] = 9; },
                      {"meshes[0].primitives[0].material = 9", "out of range"}));
    c.push_back(point(
        "BaseColorOutOfRange",
        [](Json& d) {
            d["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {1.5, 0.0, 0.0, 1.0};
        },
        {"materials[0].pbrMetallicRoughness.baseColorFactor[0] = 1.5", "must be in [0, 1]"}));
    c.push_back(spot(
        "BaseColorTextureOutOfRange",
        [](Json& d) { d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 3; },
        {"materials[0].pbrMetallicRoughness.baseColorTexture.index = 3", "out of range"}));
    c.push_back(point(
        "TrianglesAboveCap", [](Json&) {}, {"LoadLimits::maxTriangles"},
        LoadLimits{.maxTriangles = 2}));
    c.push_back(point(
        "BuffersAboveCap", [](Json&) {},
        {"buffers[0].byteLength = 176", "LoadLimits::maxBufferBytes"},
        LoadLimits{.maxBufferBytes = 100}));

    // --- Nodes ---
    c.push_back(point("NodeCycle",
                      [](Json& d) {
                          // lamp-arm <-> lamp, detached from the root: one parent each.
                          d["nodes"][0]["children"] = {1, 4};
                          d["nodes"][3]["children"] = {2};
                      },
                      {"nodes[", "a cycle in children"}));
    c.push_back(point("NodeOwnChild", [](Json& d) { d["nodes"][1]["children"] = {1}; },
                      {"nodes[1].children[0]", "its own child"}));
    c.push_back(point("NodeTwoParents", [](Json& d) { d["nodes"][1]["children"] = {4}; },
                      {"nodes[1].children[0]", "already a child of nodes[0]", "reachable twice"}));
    c.push_back(point("NodeChildOutOfRange", [](Json& d) { d["nodes"][0]["children"][0] = 99; },
                      {"nodes[0].children[0] = 99", "out of range (6 nodes)"}));
    c.push_back(point("SceneRootOutOfRange",
                      [](Json& d) {
                          d["scenes"][0]["nodes"] = {0, 42};
                      },
                      {"scenes[0].nodes[1] = 42", "out of range"}));
    c.push_back(point("SceneRootListedTwice",
                      [](Json& d) {
                          d["scenes"][0]["nodes"] = {0, 0};
                      },
                      {"scenes[0].nodes[1]", "listed twice"}));
    c.push_back(point("SceneRootIsAChild",
                      [](Json& d) {
                          d["scenes"][0]["nodes"] = {0, 5, 4};
                      },
                      {"scenes[0].nodes[2]", "child of nodes[0]", "reachable twice"}));
    c.push_back(point("SceneIndexOutOfRange", [](Json& d) { d["scene"] = 3; },
                      {"scene = 3", "out of range"}));
    c.push_back(point("MatrixAndTrs",
                      [](Json& d) {
                          d["nodes"][2]["translation"] = {0.0, 0.0, 0.0};
                      },
                      {"nodes[2]", "both matrix and translation"}));
    c.push_back(point("MatrixNotAffine", [](Json& d) { d["nodes"][2]["matrix"][3] = 0.5; },
                      {"nodes[2].matrix", "not an affine transform"}));
    c.push_back(point("TranslationNotNumbers",
                      [](Json& d) {
                          d["nodes"][0]["translation"] = {"x", 2.0, 3.0};
                      },
                      {"nodes[0].translation[0]", "must be a number"}));
    c.push_back(point("ScaleWrongLength",
                      [](Json& d) {
                          d["nodes"][0]["scale"] = {2.0, 2.0};
                      },
                      {"nodes[0].scale", "array of 3 numbers"}));
    c.push_back(point("ZeroQuaternion",
                      [](Json& d) {
                          d["nodes"][0]["rotation"] = {0.0, 0.0, 0.0, 0.0};
                      },
                      {"nodes[0].rotation", "zero-length quaternion"}));
    c.push_back(point("TransformOverflowsToInf",
                      [](Json& d) {
                          d["nodes"][0]["scale"] = {1e200, 1e200, 1e200};
                          d["nodes"][4]["scale"] = {1e200, 1e200, 1e200};
                      },
                      {"nodes[4]", "world transform is not finite"}));

    // --- Camera ---
    c.push_back(point("NoCamera", [](Json& d) { d["nodes"][1].erase("camera"); },
                      {"no camera", "scenes[0]"}));
    c.push_back(point("OrthographicCamera",
                      [](Json& d) {
                          d["cameras"][0] = {
                              {"type", "orthographic"},
                              {"orthographic",
                               {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 10.0}}}};
                      },
                      {"nodes[1].camera", "orthographic", "only perspective"}));
    c.push_back(point("ZfarMissing", [](Json& d) { perspective(d).erase("zfar"); },
                      {"cameras[0].perspective.zfar", "missing", "finite far plane"}));
    c.push_back(point("ZfarBelowZnear", [](Json& d) { perspective(d)["zfar"] = 0.05; },
                      {"cameras[0].perspective.zfar = 0.05", "zfar must be > znear (0.1)"}));
    c.push_back(point("ZnearZero", [](Json& d) { perspective(d)["znear"] = 0.0; },
                      {"cameras[0].perspective.znear = 0", "znear must be finite and > 0"}));
    c.push_back(point("YfovZero", [](Json& d) { perspective(d)["yfov"] = 0.0; },
                      {"cameras[0].perspective.yfov = 0", "yfov must be > 0 and < pi"}));
    c.push_back(point("YfovPi", [](Json& d) { perspective(d)["yfov"] = 3.2; },
                      {"cameras[0].perspective.yfov = 3.2", "yfov must be > 0 and < pi"}));

    // --- Light ---
    c.push_back(point("NoLight", [](Json& d) { d["nodes"][3].erase("extensions"); },
                      {"no light", "KHR_lights_punctual"}));
    c.push_back(
        point("LightIndexOutOfRange",
              [](Json& d) { d["nodes"][3]["extensions"]["KHR_lights_punctual"]["light"] = 4; },
              {"nodes[3].extensions.KHR_lights_punctual.light = 4", "out of range (1 lights"}));
    c.push_back(point("LightTypeUnknown", [](Json& d) { pointLight(d)["type"] = "area"; },
                      {"extensions.KHR_lights_punctual.lights[0].type = \"area\"", "must be"}));
    c.push_back(point("LightIntensityNegative", [](Json& d) { pointLight(d)["intensity"] = -1.0; },
                      {"extensions.KHR_lights_punctual.lights[0].intensity = -1", ">= 0"}));
    c.push_back(point("LightColorNegative",
                      [](Json& d) {
                          pointLight(d)["color"] = {1.0, -0.5, 0.0};
                      },
                      {"extensions.KHR_lights_punctual.lights[0].color", ">= 0"}));
    c.push_back(point("LightColorNotANumber",
                      [](Json& d) {
                          pointLight(d)["color"] = {1.0, "red", 0.0};
                      },
                      {"extensions.KHR_lights_punctual.lights[0].color[1]", "must be a number"}));
    c.push_back(point("LightIntensityOverflows",
                      [](Json& d) {
                          pointLight(d)["intensity"] = 1e300;
                          pointLight(d)["color"] = {1e300, 1.0, 1.0};
                      },
                      {"lights[0].intensity", "must be finite"}));
    c.push_back(spot("SpotInnerNotBelowOuter",
                     [](Json& d) { pointLight(d)["spot"]["innerConeAngle"] = 0.5; },
                     {"extensions.KHR_lights_punctual.lights[0].spot",
                      "0 <= innerConeAngle < outerConeAngle <= pi/2"}));
    c.push_back(spot("SpotOuterAboveHalfPi",
                     [](Json& d) { pointLight(d)["spot"]["outerConeAngle"] = 1.6; },
                     {"lights[0].spot", "outerConeAngle <= pi/2"}));
    c.push_back(spot("SpotInnerNegative",
                     [](Json& d) { pointLight(d)["spot"]["innerConeAngle"] = -0.1; },
                     {"lights[0].spot", "0 <= innerConeAngle"}));
    c.push_back(spot("SpotZeroScale",
                     [](Json& d) {
                         d["nodes"][1]["scale"] = {0.0, 0.0, 0.0};
                     },
                     {"nodes[1]", "zero scale", "spot light's direction is degenerate"}));
    c.push_back(point("ProjectorOnPointLight",
                      [](Json& d) {
                          d["nodes"][3]["extensions"]["VOLSHADOW_light_texture"] = {{"texture", 0}};
                      },
                      {"nodes[3].extensions.VOLSHADOW_light_texture", "only spot lights",
                       "this light is point"}));
    c.push_back(
        spot("ProjectorTextureOutOfRange",
             [](Json& d) { d["nodes"][1]["extensions"]["VOLSHADOW_light_texture"]["texture"] = 5; },
             {"nodes[1].extensions.VOLSHADOW_light_texture.texture = 5", "out of range"}));

    // --- Medium ---
    c.push_back(
        point("SigmaSNegative",
              [](Json& d) {
                  medium(d)["sigmaS"] = {0.1, -0.2, 0.3};
              },
              {"extensions.VOLSHADOW_medium.sigmaS = 0.1,-0.2,0.3", "sigmaS must be >= 0"}));
    c.push_back(point("SigmaANegative",
                      [](Json& d) {
                          medium(d)["sigmaA"] = {-1.0, 0.0, 0.0};
                      },
                      {"extensions.VOLSHADOW_medium.sigmaA", "sigmaA must be >= 0"}));
    c.push_back(point("SigmaSMissing", [](Json& d) { medium(d).erase("sigmaS"); },
                      {"extensions.VOLSHADOW_medium.sigmaS", "missing"}));
    c.push_back(point("PhaseGOne", [](Json& d) { medium(d)["g"] = 1.0; },
                      {"extensions.VOLSHADOW_medium.g = 1", "|g| must be < 1"}));
    c.push_back(point("PhaseGBelowMinusOne", [](Json& d) { medium(d)["g"] = -1.5; },
                      {"extensions.VOLSHADOW_medium.g = -1.5", "|g| must be < 1"}));

    // --- URIs ---
    c.push_back(spot("UriAbsolute", [](Json& d) { d["buffers"][0]["uri"] = "/etc/passwd"; },
                     {"buffers[0].uri = \"/etc/passwd\"", "absolute path"}));
    c.push_back(spot("UriDotDot", [](Json& d) { d["buffers"][0]["uri"] = "../spot_projector.bin"; },
                     {"buffers[0].uri", "contains \"..\""}));
    c.push_back(spot("UriEncodedDotDot",
                     [](Json& d) { d["buffers"][0]["uri"] = "%2e%2e/spot_projector.bin"; },
                     {"buffers[0].uri", "contains \"..\""}));
    c.push_back(spot("UriScheme",
                     [](Json& d) { d["buffers"][0]["uri"] = "http://example.com/a.bin"; },
                     {"buffers[0].uri", "URI scheme"}));
    c.push_back(spot("UriSchemeWithoutSlashes",
                     [](Json& d) { d["buffers"][0]["uri"] = "file:spot_projector.bin"; },
                     {"buffers[0].uri", "URI scheme"}));
    c.push_back(spot("ImageUriScheme", [](Json& d) { d["images"][0]["uri"] = "https://x/y.png"; },
                     {"images[0].uri", "URI scheme"}));
    c.push_back(spot("UnsupportedDataUri",
                     [](Json& d) { d["images"][0]["uri"] = "data:image/png,not-base64"; },
                     {"images[0].uri", "unsupported data: URI"}));

    // --- Images ---
    c.push_back(spot(
        "ImageAboveByteCap", [](Json&) {},
        {"images[0]", "80 encoded bytes", "LoadLimits::maxImageBytes"},
        LoadLimits{.maxImageBytes = 50}));
    c.push_back(spot(
        "ImageAboveSideCap", [](Json&) {}, {"images[0]", "2x2 pixels", "LoadLimits::maxImageSide"},
        LoadLimits{.maxImageSide = 1}));
    c.push_back(spot("ImageHeaderClaimsHugeSize",
                     [](Json& d) {
                         std::string png = test::readBytes(test::scenesDir() / "tiny_2x2.png");
                         png.replace(16, 8, std::string("\x00\x01\x86\xa0\x00\x01\x86\xa0", 8));
                         d["images"][0]["uri"] = "data:image/png;base64," + test::base64(png);
                     },
                     {"images[0]", "100000x100000 pixels", "LoadLimits::maxImageSide"}));
    c.push_back(spot("ImageNotPngOrJpeg",
                     [](Json& d) {
                         d["images"][0]["uri"] =
                             "data:image/gif;base64," +
                             test::base64(std::string("GIF89a\x02\x00\x02\x00", 10));
                     },
                     {"images[0]", "not a PNG or JPEG"}));
    c.push_back(spot("ImageFileMissing", [](Json& d) { d["images"][0]["uri"] = "absent.png"; },
                     {"images[0].uri = \"absent.png\"", "file not found"}));
    return c;
}

// gtest prints a case by its name, not its bytes.
void PrintTo(const RefusalCase& c, std::ostream* os) {
    *os << c.name;
}

class SceneRefusal : public ::testing::TestWithParam<RefusalCase> {};

TEST_P(SceneRefusal, NamesFileFieldAndProblem) {
    const RefusalCase& c = GetParam();
    TempDir dir;
    const fs::path file = c.make(dir);
    const std::string message = test::loadError(file, c.limits);
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    for (const std::string& word : c.words) {
        EXPECT_THAT(message, ::testing::HasSubstr(word));
    }
}

INSTANTIATE_TEST_SUITE_P(SceneKinds, SceneRefusal, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<RefusalCase>& param) {
                             return param.param.name;
                         });

}  // namespace
}  // namespace vs::scene
