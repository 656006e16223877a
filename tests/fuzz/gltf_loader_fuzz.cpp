// libFuzzer entry point for the glTF loader. Any input must either load or be refused with a
// vs::Error whose message starts with the name the loader was given; a crash, a sanitizer
// report or any other exception is a bug. External URIs resolve inside the corpus folder.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>

#include "core/error.hpp"
#include "fuzz_entry.hpp"
#include "scene/gltf_loader.hpp"

#ifndef VOLSHADOW_FUZZ_BASE_DIR
#define VOLSHADOW_FUZZ_BASE_DIR ""
#endif

namespace {

constexpr const char* kInputName = "fuzz-input";

// Small caps keep each run fast and far from the machine's memory; the logic they guard is the
// same at any size.
vs::scene::LoadLimits fuzzLimits() {
    vs::scene::LoadLimits limits;
    limits.maxFileBytes = 1u << 20;
    limits.maxBufferBytes = 1u << 20;
    limits.maxImageBytes = 1u << 20;
    limits.maxImageSide = 256;
    limits.maxTriangles = 100'000;
    limits.maxVertices = 300'000;
    limits.maxJsonValues = 100'000;
    return limits;
}

}  // namespace

namespace vs::fuzz {

bool loadOrRefuse(const uint8_t* data, size_t size, std::string* refusal) {
    static const vs::scene::LoadLimits limits = fuzzLimits();
    try {
        const vs::scene::Scene scene = vs::scene::loadSceneFromMemory(
            std::as_bytes(std::span(data, size)), kInputName, VOLSHADOW_FUZZ_BASE_DIR, limits);
        if (scene.source != kInputName) {
            std::abort();
        }
        return true;
    } catch (const vs::Error& e) {
        // Every refusal must name the file it refuses.
        if (std::strncmp(e.what(), kInputName, std::strlen(kInputName)) != 0) {
            std::abort();
        }
        if (refusal != nullptr) {
            *refusal = e.what();
        }
        return false;
    }
}

}  // namespace vs::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    (void)vs::fuzz::loadOrRefuse(data, size);
    return 0;
}
