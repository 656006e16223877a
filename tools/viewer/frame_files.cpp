#include "viewer/frame_files.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "image/image_io.hpp"

namespace vs::viewer {

std::filesystem::path frameStem(const std::filesystem::path& dir, uint64_t frame) {
    return dir / fmt::format("frame_{:04d}", frame);
}

void writeFrameFiles(const std::filesystem::path& stem, const FramePixels& pixels) {
    std::filesystem::path exr = stem;
    exr += ".exr";
    std::filesystem::path png = stem;
    png += ".png";
    if (const size_t bad = countNonFinite(pixels.linear); bad > 0) {
        fail("{}: {} NaN or infinite samples in the frame; nothing written", exr.string(), bad);
    }
    writeImage(exr, pixels.linear);
    writeSrgb8Png(png, pixels.width, pixels.height, pixels.rgb);
}

void prepareFramesDir(const std::filesystem::path& dir, const std::string& flag) {
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error || !std::filesystem::is_directory(dir)) {
        fail("{} {}: cannot make the folder ({})", flag, dir.string(),
             error ? error.message() : "a file of that name is in the way");
    }
}

}  // namespace vs::viewer
