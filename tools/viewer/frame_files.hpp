#pragma once
// A frame as files: the linear AOV as EXR, the picture as shown (sRGB codes) as PNG.

#include <cstdint>
#include <filesystem>
#include <string>

#include "viewer/host_renderer.hpp"

namespace vs::viewer {

/// DIR/frame_NNNN (the frame number, four digits or more); add ".exr" or ".png".
std::filesystem::path frameStem(const std::filesystem::path& dir, uint64_t frame);

/// Writes `stem`.exr and `stem`.png; throws vs::Error naming the file (and writes neither
/// when the image holds NaN or Inf).
void writeFrameFiles(const std::filesystem::path& stem, const FramePixels& pixels);

/// Makes `dir` (and its parents); throws vs::Error naming the flag and the folder.
void prepareFramesDir(const std::filesystem::path& dir, const std::string& flag);

}  // namespace vs::viewer
