#pragma once
// Helpers for the scene loader tests: the committed test scenes, a temporary folder, a way to
// write a modified scene and collect the loader's error, and a builder for scenes whose binary
// geometry a test chooses (bad indices, NaN positions, ...).

#include <atomic>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "scene/gltf_loader.hpp"

namespace vs::scene::test {

using Json = nlohmann::json;

inline std::filesystem::path scenesDir() {
    return std::filesystem::path(VOLSHADOW_TEST_DIR) / "data" / "scenes";
}

inline Json readJson(const std::filesystem::path& path) {
    std::ifstream in(path);
    return Json::parse(in);
}

inline void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A fresh folder under the system temp directory, removed with everything in it.
class TempDir {
public:
    TempDir() {
        static std::atomic<int> counter{0};
        path_ = std::filesystem::temp_directory_path() /
                ("volshadow-scene-test-" + std::to_string(::getpid()) + "-" +
                 std::to_string(counter++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path write(const std::string& name, const Json& doc) const {
        const auto file = path_ / name;
        writeBytes(file, doc.dump(1));
        return file;
    }
    std::filesystem::path writeRaw(const std::string& name, const std::string& bytes) const {
        const auto file = path_ / name;
        writeBytes(file, bytes);
        return file;
    }

private:
    std::filesystem::path path_;
};

/// The loader's message for `file`, or a test failure and "" when it loads.
inline std::string loadError(const std::filesystem::path& file, const LoadLimits& limits = {}) {
    try {
        (void)loadScene(file, limits);
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << file << " loaded, but a refusal was expected";
    return {};
}

inline std::string base64(const std::string& bytes) {
    static constexpr char kAlphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const uint32_t v = (uint32_t{static_cast<unsigned char>(bytes[i])} << 16) |
                           (uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8) |
                           static_cast<unsigned char>(bytes[i + 2]);
        for (int k = 3; k >= 0; --k) {
            out += kAlphabet[(v >> (6 * k)) & 63];
        }
    }
    const std::size_t rest = bytes.size() - i;
    if (rest > 0) {
        uint32_t v = uint32_t{static_cast<unsigned char>(bytes[i])} << 16;
        if (rest == 2) {
            v |= uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8;
        }
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

inline std::string unbase64(const std::string& text) {
    std::string out;
    uint32_t bits = 0;
    int count = 0;
    for (char c : text) {
        const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        const char* at = c == '\0' ? nullptr : std::strchr(alphabet, c);
        if (!at) {
            break;
        }
        bits = (bits << 6) | static_cast<uint32_t>(at - alphabet);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out += static_cast<char>((bits >> count) & 0xFF);
        }
    }
    return out;
}

inline std::string dataUri(const std::string& bytes) {
    return "data:application/octet-stream;base64," + base64(bytes);
}

/// Geometry for sceneWithGeometry; empty vectors are left out of the file.
struct Geometry {
    std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};  // xyz per vertex
    std::vector<float> normals;                                  // xyz per vertex
    std::vector<float> uvs;                                      // uv per vertex
    std::vector<uint32_t> indices;                               // written as UNSIGNED_INT
};

/// A complete minimal scene: camera at (0,0,5) looking down -Z, a point light at (0,3,0), and
/// one mesh node at the origin holding `g` in a data-URI buffer. Accessor 0 is POSITION, then
/// NORMAL, TEXCOORD_0 and indices in that order when present.
inline Json sceneWithGeometry(const Geometry& g) {
    std::string bin;
    Json views = Json::array();
    Json accessors = Json::array();
    Json attributes = Json::object();
    Json primitive = Json::object();
    auto add = [&](const void* data, std::size_t bytes, std::size_t count, int component,
                   const char* type) {
        while (bin.size() % 4 != 0) {
            bin += '\0';
        }
        views.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}});
        bin.append(static_cast<const char*>(data), bytes);
        accessors.push_back({{"bufferView", views.size() - 1},
                             {"componentType", component},
                             {"count", count},
                             {"type", type}});
        return accessors.size() - 1;
    };
    attributes["POSITION"] =
        add(g.positions.data(), g.positions.size() * 4, g.positions.size() / 3, 5126, "VEC3");
    if (!g.normals.empty()) {
        attributes["NORMAL"] =
            add(g.normals.data(), g.normals.size() * 4, g.normals.size() / 3, 5126, "VEC3");
    }
    if (!g.uvs.empty()) {
        attributes["TEXCOORD_0"] =
            add(g.uvs.data(), g.uvs.size() * 4, g.uvs.size() / 2, 5126, "VEC2");
    }
    primitive["attributes"] = attributes;
    if (!g.indices.empty()) {
        primitive["indices"] =
            add(g.indices.data(), g.indices.size() * 4, g.indices.size(), 5125, "SCALAR");
    }
    Json doc = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"KHR_lights_punctual"}},
        {"extensions",
         {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}, {"intensity", 5.0}}}}}}}},
        {"scenes", {{{"nodes", {0, 1, 2}}}}},
        {"nodes",
         {{{"name", "camera"}, {"translation", {0.0, 0.0, 5.0}}, {"camera", 0}},
          {{"name", "light"},
           {"translation", {0.0, 3.0, 0.0}},
           {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
          {{"name", "mesh"}, {"mesh", 0}}}},
        {"cameras",
         {{{"type", "perspective"},
           {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 100.0}}}}}},
        {"meshes", {{{"primitives", {primitive}}}}},
        {"buffers", {{{"byteLength", bin.size()}, {"uri", dataUri(bin)}}}},
        {"bufferViews", views},
        {"accessors", accessors},
    };
    return doc;
}

/// A .glb holding `doc` (its buffer 0 must have no uri) and `bin`.
inline std::string makeGlb(const Json& doc, std::string bin) {
    std::string text = doc.dump();
    while (text.size() % 4 != 0) {
        text += ' ';
    }
    while (bin.size() % 4 != 0) {
        bin += '\0';
    }
    auto u32 = [](uint32_t v) {
        std::string s(4, '\0');
        std::memcpy(s.data(), &v, 4);
        return s;
    };
    std::string body = u32(static_cast<uint32_t>(text.size())) + u32(0x4E4F534A) + text;
    if (!bin.empty()) {
        body += u32(static_cast<uint32_t>(bin.size())) + u32(0x004E4942) + bin;
    }
    return u32(0x46546C67) + u32(2) + u32(static_cast<uint32_t>(12 + body.size())) + body;
}

}  // namespace vs::scene::test
