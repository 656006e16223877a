// The loader's stages in order: read (capped), split a .glb, parse and check the JSON, pre-scan
// the resources, let tinygltf build its model through our callbacks, then build and validate
// the scene. Each stage lives in its own gltf_*.cpp file.

#include "scene/gltf_loader.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <new>
#include <system_error>

#include "scene/gltf_context.hpp"
#include "scene/scene_completion.hpp"
#include "scene/scene_validation.hpp"

namespace vs::scene {

namespace {

using gltf::Context;
using gltf::Json;

constexpr std::array<std::string_view, 3> kSupportedExtensions = {
    "KHR_lights_punctual", "VOLSHADOW_medium", "VOLSHADOW_light_texture"};

void checkAsset(const Context& ctx) {
    const Json* asset = gltf::member(ctx.json, "asset");
    if (!asset) {
        ctx.fail("asset: missing (not a glTF file?)");
    }
    gltf::object(ctx, *asset, "asset");
    const Json* version = gltf::member(*asset, "version");
    if (!version) {
        ctx.fail("asset.version: missing");
    }
    if (!version->is_string() || version->get_ref<const std::string&>().rfind("2.", 0) != 0) {
        ctx.fail("asset.version = {}: only glTF 2.x is supported", version->dump());
    }
}

void refuseUnsupportedRequirements(const Context& ctx) {
    const Json* required = gltf::member(ctx.json, "extensionsRequired");
    if (!required) {
        return;
    }
    if (!required->is_array()) {
        ctx.fail("extensionsRequired: must be an array");
    }
    for (std::size_t i = 0; i < required->size(); ++i) {
        const Json& name = (*required)[i];
        const bool supported =
            name.is_string() &&
            std::find(kSupportedExtensions.begin(), kSupportedExtensions.end(),
                      name.get_ref<const std::string&>()) != kSupportedExtensions.end();
        if (!supported) {
            ctx.fail("extensionsRequired[{}] = {}: not supported (volshadow supports {})", i,
                     name.dump(), fmt::join(kSupportedExtensions, ", "));
        }
    }
}

std::string trimmed(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) {
        text.pop_back();
    }
    std::replace(text.begin(), text.end(), '\n', ';');
    return text;
}

void runTinyGltf(Context& ctx, std::span<const std::byte> bytes, bool glb) {
    tinygltf::TinyGLTF loader;
    gltf::installCallbacks(loader, ctx);
    std::string err;
    std::string warn;
    const std::string base = ctx.baseDir.string();
    const auto size = static_cast<unsigned int>(bytes.size());
    const bool ok =
        glb ? loader.LoadBinaryFromMemory(&ctx.model, &err, &warn,
                                          reinterpret_cast<const unsigned char*>(bytes.data()),
                                          size, base, tinygltf::REQUIRE_VERSION)
            : loader.LoadASCIIFromString(&ctx.model, &err, &warn,
                                         reinterpret_cast<const char*>(bytes.data()), size, base,
                                         tinygltf::REQUIRE_VERSION);
    // Our callbacks' wording names the field; prefer it to tinygltf's.
    if (!ctx.callbackProblem.empty()) {
        ctx.fail("{}", ctx.callbackProblem);
    }
    if (!ok) {
        ctx.fail("glTF: {}", trimmed(err.empty() ? std::string("tinygltf refused the file") : err));
    }
    for (std::size_t i = 0; i < ctx.model.images.size(); ++i) {
        // tinygltf only warns when an external image cannot be loaded.
        if (ctx.model.images[i].image.empty()) {
            ctx.fail("images[{}]: could not be loaded ({})", i,
                     trimmed(warn.empty() ? std::string("no pixel data") : warn));
        }
    }
}

SceneFile loadChecked(std::span<const std::byte> bytes, std::string_view name,
                      const std::filesystem::path& baseDir, const LoadLimits& limits) {
    Context ctx;
    ctx.name = std::string(name);
    ctx.limits = limits;
    // Indices and draw ranges are 32-bit.
    constexpr uint64_t kMax32 = std::numeric_limits<uint32_t>::max();
    ctx.limits.maxVertices = std::min(ctx.limits.maxVertices, kMax32);
    ctx.limits.maxTriangles = std::min(ctx.limits.maxTriangles, kMax32 / 3);
    if (!baseDir.empty()) {
        ctx.baseDir = std::filesystem::absolute(baseDir).lexically_normal();
    }

    if (bytes.size() > limits.maxFileBytes) {
        ctx.fail("{} bytes, above the limit of {} (LoadLimits::maxFileBytes)", bytes.size(),
                 limits.maxFileBytes);
    }
    if (bytes.size() >= std::numeric_limits<unsigned int>::max()) {
        ctx.fail("{} bytes: glTF files of 4 GiB or more are not supported", bytes.size());
    }

    const bool glb = gltf::isGlb(bytes);
    std::optional<uint64_t> binBytes;
    std::span<const std::byte> jsonText = bytes;
    if (glb) {
        const gltf::GlbChunks chunks = gltf::splitGlb(ctx, bytes);
        jsonText = chunks.json;
        if (chunks.bin) {
            binBytes = chunks.bin->size();
        }
    }
    ctx.json = gltf::parseJson(ctx, jsonText);
    checkAsset(ctx);
    refuseUnsupportedRequirements(ctx);
    gltf::scanResources(ctx, glb, binBytes);
    runTinyGltf(ctx, bytes, glb);

    SceneFile file;
    Scene& scene = file.scene;
    scene.source = ctx.name;
    file.sceneIndex = gltf::defaultSceneIndex(ctx);
    const auto instances = gltf::traverseDefaultScene(ctx);
    const std::optional<Camera> camera = gltf::extractCamera(ctx, instances);
    file.hasCamera = camera.has_value();
    scene.camera = camera.value_or(Camera{});
    file.lights = gltf::extractLights(ctx, instances, scene);
    if (!file.lights.empty()) {
        scene.light = file.lights.front().light;
    }
    scene.medium = gltf::extractMedium(ctx);
    gltf::extractMaterials(ctx, scene);
    gltf::extractGeometry(ctx, instances, scene);
    validateScene(scene);
    for (std::size_t i = 1; i < file.lights.size(); ++i) {
        validateLight(file.lights[i].light, scene.textures.size(), scene.source);
    }
    return file;
}

}  // namespace

SceneFile loadSceneFileFromMemory(std::span<const std::byte> bytes,
                                  std::string_view nameForMessages,
                                  const std::filesystem::path& baseDir, const LoadLimits& limits) {
    try {
        return loadChecked(bytes, nameForMessages, baseDir, limits);
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        fail("{}: out of memory while loading", nameForMessages);
    } catch (const std::exception& e) {
        // Nothing in the loader should throw anything else; if a library does, it is still a
        // refusal of this file, not a crash.
        fail("{}: {}", nameForMessages, e.what());
    }
}

SceneFile loadSceneFile(const std::filesystem::path& file, const LoadLimits& limits) {
    const std::string name = file.string();
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (!std::filesystem::exists(status)) {
        fail("{}: cannot open: no such file", name);
    }
    if (!std::filesystem::is_regular_file(status)) {
        fail("{}: cannot open: not a regular file", name);
    }
    const uint64_t size = std::filesystem::file_size(file, ec);
    if (ec) {
        fail("{}: cannot open: {}", name, ec.message());
    }
    // Checked before reading, so that an oversized file costs nothing.
    if (size > limits.maxFileBytes) {
        fail("{}: {} bytes, above the limit of {} (LoadLimits::maxFileBytes)", name, size,
             limits.maxFileBytes);
    }
    std::vector<std::byte> bytes;
    try {
        bytes.resize(static_cast<std::size_t>(size));
    } catch (const std::bad_alloc&) {
        fail("{}: out of memory reading {} bytes", name, size);
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        fail("{}: cannot open: {}", name, std::strerror(errno));
    }
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
    if (static_cast<uint64_t>(in.gcount()) != size) {
        fail("{}: cannot read: got {} of {} bytes", name, in.gcount(), size);
    }
    std::filesystem::path baseDir = file.parent_path();
    if (baseDir.empty()) {
        baseDir = ".";
    }
    return loadSceneFileFromMemory(bytes, name, baseDir, limits);
}

Scene loadScene(const std::filesystem::path& file, const LoadLimits& limits) {
    return requireFileCameraAndLight(loadSceneFile(file, limits));
}

Scene loadSceneFromMemory(std::span<const std::byte> bytes, std::string_view nameForMessages,
                          const std::filesystem::path& baseDir, const LoadLimits& limits) {
    return requireFileCameraAndLight(
        loadSceneFileFromMemory(bytes, nameForMessages, baseDir, limits));
}

}  // namespace vs::scene
