#pragma once
// The frame's pictures as files: scatter and transmittance as float EXR (what the test
// compares with `volshadow render --aov scatter|transmittance`), and the composite
// surface * transmittance + scatter as an sRGB PNG to look at.

#include <string>

#include "frame_loop.hpp"

namespace host {

/// Writes `<dir>/<prefix>-scatter.exr`, `-transmittance.exr` and `-composite.png`. Throws
/// host::Failure naming the file that could not be written.
void writeImages(const FramePixels& pixels, const std::string& dir, const std::string& prefix);

/// Pixels (any of the three) that are NaN or infinite.
size_t nonFinitePixels(const FramePixels& pixels);

}  // namespace host
