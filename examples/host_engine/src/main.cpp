// host_engine: an engine with its own Vulkan device, scene and raster passes that adds
// volshadow's volumetric shadows, through its frame graph (way a) and through record() (way
// b). Exit codes: 0 success; 1 a failure (bad scene, Vulkan, volshadow, validation message,
// non-finite pixel); 2 a bad command line.

#include <chrono>
#include <cstdio>
#include <exception>

#include "check.hpp"
#include "frame_loop.hpp"
#include "image_output.hpp"
#include "options.hpp"
#include "scene.hpp"
#include "volshadow/volshadow.hpp"
#include "vulkan_device.hpp"

namespace {

int run(const host::Options& options) {
    const auto start = std::chrono::steady_clock::now();
    const host::Scene scene = host::loadScene(options.scene);
    host::VulkanDevice device(options.validate, options.device);
    std::printf("host_engine: volshadow %s on %s%s\n", VOLSHADOW_VERSION_STRING,
                device.name().c_str(), options.validate ? " with validation" : "");
    std::vector<std::pair<host::Way, const char*>> ways;
    if (options.way != host::Way::Record) {
        ways.emplace_back(host::Way::Plan, "plan");
    }
    if (options.way != host::Way::Plan) {
        ways.emplace_back(host::Way::Record, "record");
    }
    {
        host::FrameLoop loop(device, scene, options);
        for (const auto& [way, name] : ways) {
            const host::FramePixels pixels = loop.run(way);
            if (const size_t bad = host::nonFinitePixels(pixels)) {
                host::fail(std::string(name) + ": " + std::to_string(bad) +
                           " NaN or infinite values in the frame's images");
            }
            host::writeImages(pixels, options.outputDir, name);
            std::printf(
                "host_engine: %s: %u frames, wrote %s/%s-{scatter,transmittance}.exr, "
                "%s-composite.png\n",
                name, options.frames, options.outputDir.c_str(), name, name);
        }
    }
    if (const size_t messages = device.validationMessages()) {
        std::fprintf(stderr, "host_engine: %zu validation messages\n", messages);
        return 1;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("host_engine: done in %.2f s\n", seconds);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    host::Options options;
    try {
        bool help = false;
        options = host::parseOptions(argc, argv, help);
        if (help) {
            std::fputs(host::kUsage, stdout);
            return 0;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "host_engine: %s\n%s", e.what(), host::kUsage);
        return 2;
    }
    try {
        return run(options);
    } catch (const volshadow::Error& e) {
        std::fprintf(stderr, "host_engine: volshadow: %s\n", e.what());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "host_engine: %s\n", e.what());
    }
    return 1;
}
