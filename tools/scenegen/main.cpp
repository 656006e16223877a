// volshadow-scenegen OUTDIR: writes every shipped scene (scenes/*.gltf) into OUTDIR.
// The output is a pure function of this program's source, so the test
// scenes.generator_output_is_current can compare it byte for byte with the committed files.
// volshadow-scenegen --house OUTDIR: writes only OUTDIR/house.gltf (house.hpp), a real-model
// workload that is not shipped (it is far over the shipped scenes' size budget).

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "gltf_writer.hpp"
#include "house.hpp"
#include "scenes.hpp"

namespace {

constexpr size_t kMaxSceneBytes =
    size_t{300} * 1024;  // the default scene is compiled into the binary

void writeFile(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
        throw std::runtime_error("cannot write " + path.string());
    }
}

}  // namespace

int main(int argc, char** argv) {
    const bool house = argc == 3 && std::string(argv[1]) == "--house";
    if (argc != 2 && !house) {
        std::fprintf(stderr, "usage: %s [--house] OUTDIR\n",
                     argc > 0 ? argv[0] : "volshadow-scenegen");
        return 2;
    }
    try {
        const std::filesystem::path outDir = argv[house ? 2 : 1];
        std::filesystem::create_directories(outDir);
        if (house) {
            const vs::scenegen::SceneDesc scene = vs::scenegen::makeHouse();
            const std::string text = vs::scenegen::toGltf(scene);
            writeFile(outDir / scene.fileName, text);
            size_t triangles = 0;
            size_t nodes = 0;
            for (const vs::scenegen::SurfaceDesc& s : scene.surfaces) {
                triangles += s.mesh.indices().size() / 3;
                nodes += s.mesh.empty() ? 0 : 1;
            }
            std::printf("%s: %zu bytes, %zu mesh nodes, %zu triangles\n",
                        (outDir / scene.fileName).string().c_str(), text.size(), nodes, triangles);
            return 0;
        }
        for (const vs::scenegen::SceneDesc& scene : vs::scenegen::makeAllScenes()) {
            const std::string text = vs::scenegen::toGltf(scene);
            if (text.size() > kMaxSceneBytes) {
                std::fprintf(stderr, "%s: %zu bytes, over the %zu-byte budget\n",
                             scene.fileName.c_str(), text.size(), kMaxSceneBytes);
                return 1;
            }
            writeFile(outDir / scene.fileName, text);
            std::printf("%s: %zu bytes\n", (outDir / scene.fileName).string().c_str(), text.size());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volshadow-scenegen: %s\n", e.what());
        return 1;
    }
    return 0;
}
