#pragma once
// Tone mapping (fragment form): final radiance to display codes (RGBA8 UNORM holding sRGB
// codes), with the curve of engine/image/tonemap.hpp.

#include "fg/frame_graph.hpp"
#include "passes/pass_resources.hpp"

namespace vs::passes {

fg::ImageHandle addTonemapPass(fg::FrameGraph& graph, const PassResources& resources,
                               uint32_t width, uint32_t height, fg::ImageHandle radiance,
                               float exposure, fg::ImageHandle target = {});

}  // namespace vs::passes
