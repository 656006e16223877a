// Runs files through the fuzz entry point without libFuzzer, so that every build (gcc and the
// sanitizer build included) exercises the corpus, and checks each outcome by the file's name:
// a bad_* file must be refused, any other .gltf or .glb must load, and the other files (the
// buffers and images the scenes refer to) must be refused when given as a scene, since they
// are not glTF. A crash, a sanitizer report or an exception other than vs::Error fails too.
// Arguments are files or folders (every regular file inside, in name order).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_entry.hpp"

namespace {

bool mustLoad(const std::filesystem::path& file) {
    const std::string name = file.filename().string();
    const std::string ext = file.extension().string();
    return name.rfind("bad_", 0) != 0 && (ext == ".gltf" || ext == ".glb");
}

}  // namespace

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    std::vector<fs::path> inputs;
    for (int i = 1; i < argc; ++i) {
        const fs::path arg = argv[i];
        if (fs::is_directory(arg)) {
            for (const auto& entry : fs::recursive_directory_iterator(arg)) {
                if (entry.is_regular_file()) {
                    inputs.push_back(entry.path());
                }
            }
        } else {
            inputs.push_back(arg);
        }
    }
    std::sort(inputs.begin(), inputs.end());
    if (inputs.empty()) {
        std::cerr << "usage: " << argv[0] << " CORPUS_DIR_OR_FILE...\n";
        return 1;
    }
    size_t wrong = 0, loaded = 0;
    for (const fs::path& input : inputs) {
        std::ifstream in(input, std::ios::binary);
        const std::vector<char> bytes{std::istreambuf_iterator<char>(in),
                                      std::istreambuf_iterator<char>()};
        std::string refusal;
        const bool ok = vs::fuzz::loadOrRefuse(reinterpret_cast<const uint8_t*>(bytes.data()),
                                               bytes.size(), &refusal);
        const bool expected = mustLoad(input);
        wrong += ok == expected ? 0 : 1;
        loaded += ok ? 1 : 0;
        std::cout << (ok == expected ? "ok   " : "FAIL ") << input.filename().string() << " ("
                  << bytes.size() << " bytes): " << (ok ? "loaded" : "refused: " + refusal)
                  << (ok == expected ? ""
                      : expected     ? " (must load)"
                                     : " (must be refused)")
                  << "\n";
    }
    std::cout << "ran " << inputs.size() << " inputs: " << loaded << " loaded, "
              << inputs.size() - loaded << " refused, " << wrong << " not as their names say\n";
    return wrong == 0 ? 0 : 1;
}
