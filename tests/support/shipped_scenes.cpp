#include "support/shipped_scenes.hpp"

#include <filesystem>

#include "scene/gltf_loader.hpp"

namespace vs::test {

scene::Scene shipped(const std::string& fileName) {
    return scene::loadScene(std::filesystem::path(VOLSHADOW_TEST_DIR).parent_path() / "scenes" /
                            fileName);
}

}  // namespace vs::test
