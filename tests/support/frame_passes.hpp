#pragma once
// A rendered frame as the pass-list tests read it: the image and the names of the passes
// that ran, in order (the GPU tests of effect culling and of the geometry passes).

#include <string>
#include <vector>

#include "image/float_image.hpp"
#include "render/renderer.hpp"

namespace vs::test {

struct Frame {
    FloatImage image;
    std::vector<std::string> passes;
};

/// The image of `result` and its passes' names.
Frame frameOf(render::FrameResult result);

/// Whether a pass whose name starts with `prefix` ran.
bool hasPass(const Frame& frame, const std::string& prefix);

}  // namespace vs::test
