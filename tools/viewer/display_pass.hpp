#pragma once
// The viewer's picture (shaders/viewer/display.frag.glsl): the chosen AOV from the host's
// surface radiance and volshadow's scatter and transmittance images, as display codes for the
// window, or linear for the EXR of a saved frame.

#include "fg/frame_graph.hpp"
#include "passes/pass_resources.hpp"
#include "viewer/view_state.hpp"

namespace vs::viewer {

struct DisplayInputs {
    fg::ImageHandle surfaceRadiance;
    fg::ImageHandle scatter;  ///< alpha: the min-max status (OutputDesc::statusInScatterAlpha)
    fg::ImageHandle transmittance;
};

/// Renders `aov` into `target` (its format: an 8-bit display image, or RGBA32F with
/// `encode` false for linear values). Returns the version written.
fg::ImageHandle addDisplayPass(fg::FrameGraph& graph, const passes::PassResources& resources,
                               const std::string& name, const DisplayInputs& inputs, DisplayAov aov,
                               float exposure, bool encode, fg::ImageHandle target);

}  // namespace vs::viewer
